add_subdirectory(plugins)
add_subdirectory(ab)
perspecta_add_test(test_core
  SOURCES test_validation.cpp test_plugins.cpp test_executor.cpp test_ab_command.cpp test_variants.cpp test_yaml_layer.cpp
    test_defaults.cpp test_nested_params.cpp test_tick_driver.cpp
  LIBRARIES perspecta_core)
target_compile_definitions(test_core PRIVATE
  TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  TEST_BAD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/bad_plugins"
  TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(test_core perspecta perspecta_test_counter perspecta_test_add perspecta_test_noise
  perspecta_test_fail perspecta_test_writer perspecta_test_reader perspecta_test_metric
  perspecta_test_scale perspecta_test_kinds perspecta_test_frame_source perspecta_test_frame_pass perspecta_test_frame_check perspecta_test_abi_mismatch test_no_descriptor)

# ab --jobs, ab --merge and GNU parallel (issue 13).
perspecta_add_test(test_ab_jobs SOURCES test_ab_jobs.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(test_ab_jobs PRIVATE
  TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/tests/plugins"
  TEST_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/configs")
add_dependencies(test_ab_jobs perspecta perspecta_test_counter perspecta_test_add perspecta_test_noise perspecta_test_writer
  perspecta_test_metric)

# Defaults declared once, by behaviour (issue 14, step 3): the kinds whose parameters bind
# into their algorithm's options, built in, checked against their described defaults.
perspecta_add_test(test_defaults_behaviour SOURCES test_defaults_behaviour.cpp
  LIBRARIES perspecta_core rgbd_object_pose_algo template_tracking_algo hmm_keypoints_algo gmr_algo promp_algo
            tum_rgbd_algo icl_nuim_algo rosbag2_player_algo normalise_algo reproject_algo cloud_map_algo tabletop_algo
            multimodal_algo csv_reader_algo trajectory_sink_algo foxglove_sink_algo smooth_algo mental_rotation_algo
            floor_extrinsics_algo perception_eval_algo synthetic_demo_algo sides_eval_algo visibility_eval_algo
            biwi_algo pcd_player_algo synthetic_world_algo images_sink_algo surface_march_algo
            voxel_traversal_algo field_of_view_algo forest_algo)
add_dependencies(test_defaults_behaviour perspecta_pose_rgbd_object perspecta_trackers_weighted_template perspecta_trackers_template
  perspecta_learners_hmm_keypoints perspecta_learners_gmr perspecta_learners_promp perspecta_sensors_tum_rgbd perspecta_sensors_icl_nuim perspecta_sensors_rosbag2
  perspecta_head_pose_normalise perspecta_sensors_reproject perspecta_mapping_cloud_map perspecta_objects_tabletop
  perspecta_learners_multimodal perspecta_learners_csv_reader perspecta_sinks_trajectory perspecta_sinks_foxglove
  perspecta_head_pose_smooth perspecta_perspective_mental_rotation perspecta_calibration_floor_extrinsics
  perspecta_eval_perception perspecta_sensors_synthetic_demo perspecta_eval_sides perspecta_eval_visibility
  perspecta_sensors_biwi perspecta_sensors_pcd_player perspecta_sensor_synthetic_world perspecta_sinks_images
  perspecta_occlusion_surface_march perspecta_occlusion_voxel_traversal perspecta_occlusion_field_of_view
  perspecta_head_pose_forest)
if(TARGET opencv_tracking_algo)   # tracker.opencv is built only with OpenCV contrib's tracking module
  target_link_libraries(test_defaults_behaviour PRIVATE opencv_tracking_algo)
  target_compile_definitions(test_defaults_behaviour PRIVATE PERSPECTA_TEST_OPENCV_TRACKER)
  add_dependencies(test_defaults_behaviour perspecta_trackers_opencv)
endif()
if(TARGET octomap_tracer_algo)   # occlusion.octomap is built only with liboctomap
  target_link_libraries(test_defaults_behaviour PRIVATE octomap_tracer_algo)
  target_compile_definitions(test_defaults_behaviour PRIVATE PERSPECTA_TEST_OCTOMAP)
  add_dependencies(test_defaults_behaviour perspecta_occlusion_octomap)
endif()
if(TARGET openni2_algo)
  target_link_libraries(test_defaults_behaviour PRIVATE openni2_algo)
  target_compile_definitions(test_defaults_behaviour PRIVATE PERSPECTA_TEST_OPENNI2)
  add_dependencies(test_defaults_behaviour perspecta_sensors_openni2)
endif()
