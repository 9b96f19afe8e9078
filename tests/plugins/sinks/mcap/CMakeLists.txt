perspecta_add_test(test_sinks_mcap SOURCES test_mcap_sink.cpp test_demo_recording.cpp test_ros2_messages.cpp
  test_ros2_round_trip.cpp
  LIBRARIES mcap_sink_algo perspecta_mcap perspecta_cdr perspecta_rosbag2 nlohmann_json::nlohmann_json yaml-cpp)
# test_demo_recording and test_ros2_round_trip run the demo graph with the built plugins.
add_dependencies(test_sinks_mcap perspecta perspecta_all_plugins)
