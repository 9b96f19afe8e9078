perspecta_add_test(test_sdk SOURCES test_params.cpp test_harness.cpp test_messages.cpp)
perspecta_add_test(test_sdk_data_text SOURCES test_data_text.cpp)

# The example plugin in sdk/examples/, built against the *installed* SDK and run by the
# installed `perspecta` from a YAML config.
if(PERSPECTA_BUILD_CORE)
  add_test(NAME sdk.installed_example_plugin
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(sdk.installed_example_plugin PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()
