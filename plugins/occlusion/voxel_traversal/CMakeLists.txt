# occlusion.voxel_traversal: the voxel grid and Algorithm 1. Other occlusion tracers
# (field_of_view) build on voxel_traversal_algo and add this folder themselves when a
# filtered build leaves it out; the guard below keeps it to one definition.
if(TARGET voxel_traversal_algo)
  return()
endif()
# The sources moved to ../grid_tracing in the scene-generator commit (41206ba, merged alone
# for issue 11); helper/occlusion's later commits replace this file by grid_tracing.cmake.
set(_grid ${CMAKE_CURRENT_SOURCE_DIR}/../grid_tracing)
add_library(voxel_traversal_algo STATIC ${_grid}/voxel_grid.cpp ${_grid}/voxel_traversal.cpp
  ${_grid}/voxel_traversal_tracer.cpp)
target_include_directories(voxel_traversal_algo PUBLIC ${_grid}/include)
target_link_libraries(voxel_traversal_algo PUBLIC perspecta_sdk)
perspecta_add_plugin(occlusion_voxel_traversal SOURCES node.cpp LIBRARIES voxel_traversal_algo)
