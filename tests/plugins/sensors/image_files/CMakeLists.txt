if(TARGET sensor_image_files)
  find_package(ZLIB REQUIRED)
  perspecta_add_test(test_sensors_image_files SOURCES test_image_files.cpp LIBRARIES sensor_image_files ZLIB::ZLIB)
endif()
