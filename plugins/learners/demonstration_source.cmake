# demonstration_source (demonstration_source/): the base of the nodes that emit recorded
# demonstrations once (demos.csv, demos.lasa): the outputs, the `demonstrations` selection and
# its check. Header-only; each reader includes this file, and the guard keeps one definition.
# demonstration_source/ has no CMakeLists.txt of its own: it is not a plugin.
if(TARGET demonstration_source)
  return()
endif()
add_library(demonstration_source INTERFACE)
target_include_directories(demonstration_source INTERFACE ${CMAKE_CURRENT_LIST_DIR}/demonstration_source/include)
target_link_libraries(demonstration_source INTERFACE perspecta_sdk)
