find_package(Boost 1.74 REQUIRED)
perspecta_add_test(test_sinks_foxglove SOURCES test_foxglove_server.cpp test_foxglove_sink.cpp test_live_view.cpp
  LIBRARIES foxglove_sink_algo Boost::headers nlohmann_json::nlohmann_json yaml-cpp)
