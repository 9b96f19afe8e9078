perspecta_add_test(test_sdk SOURCES test_params.cpp test_harness.cpp test_messages.cpp test_ports.cpp)
perspecta_add_test(test_sdk_data_text SOURCES test_data_text.cpp)
# The optional OpenCV interop header, where OpenCV is installed.
find_package(OpenCV QUIET COMPONENTS core)
if(OpenCV_FOUND)
  perspecta_add_test(test_sdk_interop_opencv SOURCES test_interop_opencv.cpp LIBRARIES opencv_core)
endif()

# The example plugin in sdk/examples/, built against the *installed* SDK and run by the
# installed `perspecta` from a YAML config.
if(PERSPECTA_BUILD_CORE)
  add_test(NAME sdk.installed_example_plugin
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  set_tests_properties(sdk.installed_example_plugin PROPERTIES TIMEOUT 600 RUN_SERIAL ON)
endif()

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
