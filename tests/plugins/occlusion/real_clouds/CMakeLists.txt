# Issue 12, acceptance 1 (real clouds): the grid-free bounds and the point oracle on PCL's
# five_people and table_scene_mug clouds and ICL-NUIM frames, for every tracer.
if(NOT TARGET surface_march_algo OR NOT TARGET voxel_traversal_algo OR NOT TARGET pcd_player_algo
   OR NOT TARGET icl_nuim_algo)
  return()
endif()
set(_tracers voxel_traversal_algo surface_march_algo)
set(_defs "")
if(TARGET octomap_tracer_algo)
  list(APPEND _tracers octomap_tracer_algo)
  list(APPEND _defs PERSPECTA_HAVE_OCTOMAP_TRACER=1)
endif()
perspecta_add_test(test_occlusion_real_clouds SOURCES test_real_cloud_bounds.cpp
  LIBRARIES ${_tracers} pcd_player_algo icl_nuim_algo)
target_compile_definitions(test_occlusion_real_clouds PRIVATE ${_defs})
