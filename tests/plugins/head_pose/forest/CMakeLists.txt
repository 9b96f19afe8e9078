perspecta_add_test(test_head_pose_forest
  SOURCES test_forest_io.cpp test_release_biwi.cpp test_convention.cpp test_forest_node.cpp test_trainer.cpp
  LIBRARIES forest_algo)

# The trainer's rendered training data (tools/train_forest), when the synthetic world is built.
if(TARGET synthetic_world_algo)
  perspecta_add_test(test_head_pose_training_data
    SOURCES test_training_data.cpp ${PROJECT_SOURCE_DIR}/tools/train_forest/head_training_data.cpp
    LIBRARIES forest_algo normalise_algo synthetic_world_algo)
  if(TARGET test_head_pose_training_data)
    target_include_directories(test_head_pose_training_data PRIVATE ${PROJECT_SOURCE_DIR}/tools/train_forest)
  endif()
endif()
