# learner.multimodal: demonstrations clustered into modes, one model per mode.
add_library(multimodal_algo STATIC src/demonstration_modes.cpp src/multimodal_learner.cpp)
target_include_directories(multimodal_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(multimodal_algo PUBLIC gmr_algo promp_algo hmm_keypoints_algo Eigen3::Eigen)
perspecta_add_plugin(learners_multimodal SOURCES node.cpp LIBRARIES multimodal_algo)
