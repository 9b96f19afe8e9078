# The markerless stages of configs/perspective_taking.yaml on one rendered 640x480 frame of
# the demo scene: floor extrinsics (estimate, and the held mode's pass-through), the map
# Omega, the tabletop objects and the people's views (mental rotation).
# Results: docs/benchmarks/perspective.md.
if(NOT TARGET tabletop_algo OR NOT TARGET cloud_map_algo OR NOT TARGET floor_extrinsics_algo
   OR NOT TARGET synthetic_world_algo OR NOT TARGET mental_rotation_algo)
  return()
endif()
perspecta_add_benchmark(bench_markerless SOURCES bench_markerless.cpp
  LIBRARIES tabletop_algo cloud_map_algo floor_extrinsics_algo synthetic_world_algo
  mental_rotation_algo)
# The demo's whole perception subgraph through the executor, with the built plugins.
if(TARGET perspecta_core)
  perspecta_add_benchmark(bench_markerless_graph SOURCES bench_markerless_graph.cpp LIBRARIES perspecta_core)
  add_dependencies(bench_markerless_graph perspecta_all_plugins)
endif()
