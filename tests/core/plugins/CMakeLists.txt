# Plugins used only by the runtime's tests and benchmarks (not on the default plugin path).
set(TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/tests/plugins)
set(TEST_PLUGIN_DIR ${TEST_PLUGIN_DIR} PARENT_SCOPE)
foreach(p counter add noise fail writer reader metric scale kinds)
  perspecta_add_plugin(test_${p} SOURCES ${p}.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})
endforeach()
perspecta_add_plugin(test_frame_source SOURCES frames.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR})
perspecta_add_plugin(test_frame_pass SOURCES frames.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} DEFINITIONS FRAME_PASS)
perspecta_add_plugin(test_frame_check SOURCES frames.cpp OUTPUT_DIRECTORY ${TEST_PLUGIN_DIR} DEFINITIONS FRAME_CHECK)
# Deliberately broken libraries, in their own folders.
perspecta_add_plugin(test_abi_mismatch SOURCES add.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/bad_plugins/abi
                     DEFINITIONS PERSPECTA_PLUGIN_SDK_ABI=999)
add_library(test_no_descriptor MODULE no_descriptor.cpp)
set_target_properties(test_no_descriptor PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                      ${CMAKE_BINARY_DIR}/tests/bad_plugins/none)
