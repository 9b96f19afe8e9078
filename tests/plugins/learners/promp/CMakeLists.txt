if(TARGET promp_algo)
  perspecta_add_test(test_learners_promp SOURCES test_promp.cpp LIBRARIES promp_algo)
endif()
