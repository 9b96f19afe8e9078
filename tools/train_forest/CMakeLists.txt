# perspecta-train-forest: trains the head-pose forest on heads rendered by the synthetic world
# (camera views, or the views behind head_pose.normalise) and evaluates it on the scenes.
if(TARGET forest_algo AND TARGET normalise_algo AND TARGET smooth_algo AND TARGET head_pose_eval_algo
   AND TARGET synthetic_world_algo AND TARGET biwi_algo)
  add_library(head_training_data STATIC head_training_data.cpp)
  target_include_directories(head_training_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(head_training_data PUBLIC forest_algo normalise_algo synthetic_world_algo)
  add_library(head_scene_evaluation STATIC scene_evaluation.cpp)
  target_include_directories(head_scene_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(head_scene_evaluation PUBLIC forest_algo normalise_algo smooth_algo head_pose_eval_algo
                        synthetic_world_algo perspecta_ab)
  add_executable(perspecta-train-forest main.cpp)
  target_link_libraries(perspecta-train-forest PRIVATE head_training_data head_scene_evaluation biwi_algo CLI11::CLI11
                        nlohmann_json::nlohmann_json)
  target_compile_definitions(perspecta-train-forest PRIVATE PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
