add_subdirectory(plugins)
add_subdirectory(ab)
perspecta_add_test(test_core
  SOURCES test_validation.cpp test_plugins.cpp test_executor.cpp test_ab_command.cpp test_variants.cpp test_yaml_layer.cpp
    test_defaults.cpp test_tick_driver.cpp
  LIBRARIES perspecta_core)
target_compile_definitions(test_core PRIVATE
  TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  TEST_BAD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/bad_plugins"
  TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(test_core perspecta perspecta_test_counter perspecta_test_add perspecta_test_noise
  perspecta_test_fail perspecta_test_writer perspecta_test_reader perspecta_test_metric
  perspecta_test_scale perspecta_test_frame_source perspecta_test_frame_pass perspecta_test_frame_check perspecta_test_abi_mismatch test_no_descriptor)

# ab --jobs, ab --merge and GNU parallel (issue 13).
perspecta_add_test(test_ab_jobs SOURCES test_ab_jobs.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(test_ab_jobs PRIVATE
  TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(test_ab_jobs perspecta perspecta_test_counter perspecta_test_add perspecta_test_noise perspecta_test_writer
  perspecta_test_metric)
