# learner.promp: probabilistic movement primitives over the phase of the demonstrations.
add_library(promp_algo STATIC src/promp.cpp)
target_include_directories(promp_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(promp_algo PUBLIC hmm_keypoints_algo Eigen3::Eigen)
perspecta_add_plugin(learners_promp SOURCES node.cpp LIBRARIES promp_algo)
