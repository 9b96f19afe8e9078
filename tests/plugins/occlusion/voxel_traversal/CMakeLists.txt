perspecta_add_test(test_occlusion_voxel_traversal
  SOURCES test_voxel_grid.cpp test_voxel_traversal.cpp test_conformance.cpp
  LIBRARIES voxel_traversal_algo)

# Acceptance against the synthetic paper scenes (Fig. 6), every tracer: needs
# sensor.synthetic_world in the build (the accuracy table: ../accuracy).
if(TARGET synthetic_world_algo)
  set(_tracers voxel_traversal_algo)
  set(_defs "")
  if(TARGET octomap_tracer_algo)
    list(APPEND _tracers octomap_tracer_algo)
    list(APPEND _defs PERSPECTA_HAVE_OCTOMAP_TRACER=1)
  endif()
  if(TARGET field_of_view_algo)
    list(APPEND _tracers field_of_view_algo)
    list(APPEND _defs PERSPECTA_HAVE_FOV_TRACER=1)
  endif()
  if(TARGET surface_march_algo)
    list(APPEND _tracers surface_march_algo)
    list(APPEND _defs PERSPECTA_HAVE_SURFACE_MARCH=1)
  endif()
  perspecta_add_test(test_occlusion_paper_scenes SOURCES test_paper_scenes.cpp
    LIBRARIES ${_tracers} synthetic_world_algo)
  target_compile_definitions(test_occlusion_paper_scenes PRIVATE ${_defs})
endif()
