# occlusion.voxel_traversal: the voxel grid and Algorithm 1 (library: ../grid_tracing.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/../grid_tracing.cmake)
perspecta_add_plugin(occlusion_voxel_traversal SOURCES node.cpp LIBRARIES voxel_traversal_algo)
