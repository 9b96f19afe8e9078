# Perspective-taking benchmarks: voxel traversal vs OctoMap castRay (same cloud, same
# rays), grid building, and the whole level-1 + level-2 step. Results:
# docs/benchmarks/perspective.md.
if(NOT TARGET voxel_traversal_algo OR NOT TARGET octomap_tracer_algo OR NOT TARGET surface_march_algo)
  return()
endif()
enable_language(C)   # PCL's CMake package pulls in VTK, whose MPI target needs C
find_package(PCL 1.10 QUIET COMPONENTS common io)
set(_libs voxel_traversal_algo octomap_tracer_algo surface_march_algo)
set(_defs "")
if(PCL_FOUND)
  list(APPEND _libs ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES})
  list(APPEND _defs PERSPECTA_HAVE_PCL=1)
endif()
if(TARGET synthetic_world_algo AND TARGET left_right_algo AND TARGET perception_matrix_algo)
  list(APPEND _libs synthetic_world_algo left_right_algo perception_matrix_algo)
  list(APPEND _defs PERSPECTA_HAVE_STEP=1)
endif()
perspecta_add_benchmark(bench_perspective_tracing SOURCES bench_tracing.cpp LIBRARIES ${_libs})
target_compile_definitions(bench_perspective_tracing PRIVATE ${_defs})
if(PCL_FOUND)
  target_include_directories(bench_perspective_tracing SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
endif()
