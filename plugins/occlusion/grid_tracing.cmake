# The voxel grid, Algorithm 1 and the occlusion.voxel_traversal node class
# (grid_tracing/): one static library shared by the grid tracers (voxel_traversal,
# field_of_view, octomap). Each includes this file; the guard keeps one definition, and a
# filtered build (PERSPECTA_PLUGINS) of any one of them still has it. grid_tracing/ has no
# CMakeLists.txt of its own: it is not a plugin.
if(TARGET voxel_traversal_algo)
  return()
endif()
set(_grid ${CMAKE_CURRENT_LIST_DIR}/grid_tracing)
add_library(voxel_traversal_algo STATIC ${_grid}/voxel_grid.cpp ${_grid}/voxel_traversal.cpp
                                        ${_grid}/voxel_traversal_tracer.cpp)
target_include_directories(voxel_traversal_algo PUBLIC ${_grid}/include)
target_link_libraries(voxel_traversal_algo PUBLIC perspecta_sdk)
