perspecta_add_test(test_sdk SOURCES test_params.cpp test_harness.cpp test_messages.cpp test_ports.cpp
                            test_dataset_player.cpp test_param_binder.cpp test_param_kinds.cpp)
perspecta_add_test(test_sdk_data_text SOURCES test_data_text.cpp)
# The optional OpenCV interop header, where OpenCV is installed.
find_package(OpenCV QUIET COMPONENTS core)
if(OpenCV_FOUND)
  perspecta_add_test(test_sdk_interop_opencv SOURCES test_interop_opencv.cpp LIBRARIES opencv_core)
endif()

# The optional PCL interop header, where PCL is installed (a PCL filter runs on a cloud).
find_package(PCL 1.10 QUIET COMPONENTS common filters)
if(PCL_FOUND)
  perspecta_add_test(test_sdk_interop_pcl SOURCES test_interop_pcl.cpp
                     LIBRARIES ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES})
  target_include_directories(test_sdk_interop_pcl SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(test_sdk_interop_pcl PRIVATE ${PCL_DEFINITIONS})
endif()

# The example plugin in sdk/examples/, built against the *installed* SDK and run by the
# installed `perspecta` from a YAML config.
if(PERSPECTA_BUILD_CORE)
  add_test(NAME sdk.installed_example_plugin
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(sdk.installed_example_plugin PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()

# A role plugin with its conformance test (sdk/examples/occlusion_tracer), built out of tree
# against the installed SDK component (perspecta::sdk + perspecta::testing) and run by ctest.
add_test(NAME sdk.installed_occlusion_tracer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_occlusion_tracer.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(sdk.installed_occlusion_tracer PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
# The occlusion conformance header's usage snippet is the example's test file, verbatim;
# docs/plugin_authors.md shows the example's files as they are built.
set(_tracer_example ${CMAKE_SOURCE_DIR}/sdk/examples/occlusion_tracer)
add_test(NAME sdk.occlusion_snippet_is_the_example
         COMMAND ${CMAKE_COMMAND}
                 -DSNIPPET_OF=${CMAKE_SOURCE_DIR}/sdk/include/perspecta/testing/conformance/occlusion_tracer.hpp
                 -DEXPECTED=${_tracer_example}/test_conformance.cpp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_verbatim.cmake)
add_test(NAME sdk.plugin_authors_shows_the_tracer_example
         COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_SOURCE_DIR}/docs/plugin_authors.md
                 "-DFILES=${_tracer_example}/straight_line_tracer.hpp|${_tracer_example}/plugin.cpp|${_tracer_example}/test_conformance.cpp|${_tracer_example}/CMakeLists.txt"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_verbatim.cmake)

# Typed ports are checked at compile time: a value of another type does not compile.
get_target_property(_sdk_includes perspecta_sdk INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(APPEND _sdk_includes ${_eigen_includes})
set(_include_flags)
foreach(dir ${_sdk_includes})
  string(REGEX REPLACE "^\\$<BUILD_INTERFACE:(.*)>$" "\\1" dir "${dir}")
  if(NOT dir MATCHES "^\\$<")
    list(APPEND _include_flags "-I${dir}")
  endif()
endforeach()
add_test(NAME sdk.typed_port_mismatch_does_not_compile
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only ${_include_flags}
                 ${CMAKE_CURRENT_SOURCE_DIR}/port_type_mismatch.cpp)
set_tests_properties(sdk.typed_port_mismatch_does_not_compile PROPERTIES
                     PASS_REGULAR_EXPRESSION "the value's type is not the port's message type")
