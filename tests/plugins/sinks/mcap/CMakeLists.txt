perspecta_add_test(test_sinks_mcap SOURCES test_mcap_sink.cpp test_demo_recording.cpp
  LIBRARIES mcap_sink_algo perspecta_mcap nlohmann_json::nlohmann_json yaml-cpp)
