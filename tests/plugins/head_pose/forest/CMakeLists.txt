perspecta_add_test(test_head_pose_forest
  SOURCES test_forest_io.cpp test_release_biwi.cpp test_convention.cpp test_forest_node.cpp test_trainer.cpp
    test_angle_estimation.cpp
  LIBRARIES forest_algo biwi_algo)

# The trainer's rendered training data (tools/train_forest), when the synthetic world is built.
if(TARGET synthetic_world_algo)
  perspecta_add_test(test_head_pose_training_data
    SOURCES test_training_data.cpp ${PROJECT_SOURCE_DIR}/tools/train_forest/head_training_data.cpp
    LIBRARIES forest_algo normalise_algo synthetic_world_algo)
  if(TARGET test_head_pose_training_data)
    target_include_directories(test_head_pose_training_data PRIVATE ${PROJECT_SOURCE_DIR}/tools/train_forest)
  endif()
endif()

# The committed forest behind head_pose.normalise on the demo and Fig. 8 scenes (the figures
# of docs/head_pose.md, "The committed forest for normalised views").
if(TARGET synthetic_world_algo AND TARGET normalise_algo AND TARGET smooth_algo AND TARGET head_pose_eval_algo)
  perspecta_add_test(test_head_pose_committed_forest
    SOURCES test_committed_forest.cpp ${PROJECT_SOURCE_DIR}/tools/train_forest/scene_evaluation.cpp
    LIBRARIES forest_algo normalise_algo smooth_algo head_pose_eval_algo synthetic_world_algo perspecta_ab)
  if(TARGET test_head_pose_committed_forest)
    target_include_directories(test_head_pose_committed_forest PRIVATE ${PROJECT_SOURCE_DIR}/tools/train_forest)
  endif()
endif()
