# perspecta_add_test(<name> SOURCES <src>... [LIBRARIES <lib>...])
# A GTest executable registered with ctest (one ctest entry per test case).
include(GoogleTest OPTIONAL)
function(perspecta_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT PERSPECTA_BUILD_TESTS)
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE perspecta_sdk perspecta_testing ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main)
  # The checkout's absolute paths go only to the sources that use them (directly or through
  # tests/core/cli_runner.hpp, tests/support/node_client.hpp): on every other source the
  # command line is the same in every clone, so ccache serves a fresh clone's build.
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(src_path "${src}" ABSOLUTE)
    if(EXISTS "${src_path}")
      file(STRINGS "${src_path}" uses_paths LIMIT_COUNT 1
           REGEX "PERSPECTA_(SOURCE|BINARY|PLUGIN)_DIR|cli_runner\\.hpp|node_client\\.hpp")
      if(uses_paths)
        set_property(SOURCE "${src_path}" TARGET_DIRECTORY ${name} APPEND PROPERTY COMPILE_DEFINITIONS
          PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
          PERSPECTA_BINARY_DIR="${CMAKE_BINARY_DIR}"
          PERSPECTA_PLUGIN_DIR="${PERSPECTA_PLUGIN_OUTPUT_DIR}")
      endif()
    endif()
  endforeach()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "PERSPECTA_PLUGIN_PATH=${PERSPECTA_PLUGIN_OUTPUT_DIR}")
endfunction()
