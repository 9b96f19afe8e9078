perspecta_add_test(test_sinks_json SOURCES test_json_sink.cpp LIBRARIES json_sink_algo)
# In a graph run by the perspecta command, with the runtime's test plugins as sources.
if(PERSPECTA_BUILD_CORE)
  perspecta_add_test(test_sinks_json_graph SOURCES test_json_sink_graph.cpp)
  target_compile_definitions(test_sinks_json_graph PRIVATE TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins")
  add_dependencies(test_sinks_json_graph perspecta perspecta_test_counter perspecta_sinks_json)
endif()
