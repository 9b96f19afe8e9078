if(TARGET multimodal_algo)
  perspecta_add_test(test_learners_multimodal SOURCES test_multimodal.cpp LIBRARIES multimodal_algo)
endif()
