# End-to-end tests of the configs in configs/ with the real plugins.
if(PERSPECTA_BUILD_CORE AND NOT PERSPECTA_PLUGINS)
  perspecta_add_test(test_integration SOURCES test_configs.cpp)
  target_compile_definitions(test_integration PRIVATE TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins")
  add_dependencies(test_integration perspecta perspecta_all_plugins)
  # The markerless demo graph on frames without floor, table, person, or points (issue 11).
  perspecta_add_test(test_bad_input SOURCES test_bad_input.cpp LIBRARIES nlohmann_json::nlohmann_json yaml-cpp)
  target_compile_definitions(test_bad_input PRIVATE TEST_PLUGIN_DIR="")
  add_dependencies(test_bad_input perspecta perspecta_all_plugins)
endif()

# The papers' experiments (configs/experiments/*.yaml) through `perspecta ab`, each headline
# figure asserted at its measured level (issue 15).
if(PERSPECTA_BUILD_CORE AND NOT PERSPECTA_PLUGINS)
  perspecta_add_test(test_experiments SOURCES test_experiments.cpp)
  target_compile_definitions(test_experiments PRIVATE TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins")
  add_dependencies(test_experiments perspecta perspecta_all_plugins)
endif()
