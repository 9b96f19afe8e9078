if(TARGET gmr_algo)
  perspecta_add_test(test_learners_gmr SOURCES test_gmr.cpp LIBRARIES gmr_algo)
endif()
