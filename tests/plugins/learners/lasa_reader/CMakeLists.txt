if(TARGET lasa_reader_algo)
  find_package(ZLIB REQUIRED)
  perspecta_add_test(test_learners_lasa_reader SOURCES test_lasa_reader.cpp test_mat5.cpp
                     LIBRARIES lasa_reader_algo ZLIB::ZLIB)
endif()
