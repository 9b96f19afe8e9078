perspecta_add_test(test_rosbag2
  SOURCES test_cdr_decoder.cpp test_bag_reader.cpp test_bag_info_command.cpp
  LIBRARIES perspecta_rosbag2 yaml-cpp PkgConfig::PERSPECTA_SQLITE3)
if(TARGET perspecta AND TARGET test_rosbag2)
  add_dependencies(test_rosbag2 perspecta)  # test_bag_info_command runs the command
endif()
