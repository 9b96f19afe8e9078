# Issue 12: every tracer on the same scenes against the analytic truth (the accuracy
# table of docs/perspective_taking.md). Needs the synthetic world and eval.visibility.
if(NOT TARGET synthetic_world_algo OR NOT TARGET visibility_eval_algo OR NOT TARGET surface_march_algo
   OR NOT TARGET voxel_traversal_algo)
  return()
endif()
set(_tracers voxel_traversal_algo surface_march_algo)
set(_defs "")
if(TARGET octomap_tracer_algo)
  list(APPEND _tracers octomap_tracer_algo)
  list(APPEND _defs PERSPECTA_HAVE_OCTOMAP_TRACER=1)
endif()
if(TARGET field_of_view_algo)
  list(APPEND _tracers field_of_view_algo)
  list(APPEND _defs PERSPECTA_HAVE_FOV_TRACER=1)
endif()
perspecta_add_test(test_occlusion_accuracy SOURCES test_accuracy_table.cpp
  LIBRARIES ${_tracers} synthetic_world_algo visibility_eval_algo)
target_compile_definitions(test_occlusion_accuracy PRIVATE ${_defs})
# Issue 12, step 1: the failures of the accuracy table's generated scenes, classified.
perspecta_add_test(test_occlusion_failures SOURCES test_failure_analysis.cpp test_development_seeds.cpp
  LIBRARIES voxel_traversal_algo surface_march_algo synthetic_world_algo visibility_eval_algo)
# Issue 12, step 3: the demo graph's S with either tracer, through the `perspecta` command.
if(PERSPECTA_BUILD_CORE AND NOT PERSPECTA_PLUGINS)
  perspecta_add_test(test_occlusion_markerless_tracers SOURCES test_markerless_tracers.cpp
    LIBRARIES synthetic_world_algo)
  target_compile_definitions(test_occlusion_markerless_tracers PRIVATE TEST_PLUGIN_DIR="")
  target_link_libraries(test_occlusion_markerless_tracers PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
  add_dependencies(test_occlusion_markerless_tracers perspecta perspecta_all_plugins)
endif()
