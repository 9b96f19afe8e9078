# learner.gmr: Gaussian mixture regression over the phase of the demonstrations.
add_library(gmr_algo STATIC src/gaussian_mixture.cpp src/gmr.cpp)
target_include_directories(gmr_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(gmr_algo PUBLIC hmm_keypoints_algo Eigen3::Eigen)
perspecta_add_plugin(learners_gmr SOURCES node.cpp LIBRARIES gmr_algo)
