# Learning a generalised trajectory from demonstrations (paper B §V): plain classes in
# hmm_keypoints_algo, two learner plugins (the paper's pipeline and the DTW-mean baseline).
add_library(hmm_keypoints_algo STATIC
  src/discrete_hmm.cpp
  src/dtw.cpp
  src/keypoints.cpp
  src/lbg.cpp
  src/model_io.cpp
  src/observations.cpp
  src/phase_alignment.cpp
  src/smoothing_spline.cpp
  src/trajectory_learner.cpp
  src/synthetic.cpp
  src/trajectory_convert.cpp
  src/trajectory_metrics.cpp)
target_include_directories(hmm_keypoints_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hmm_keypoints_algo PUBLIC perspecta_sdk Eigen3::Eigen PRIVATE yaml-cpp TBB::tbb)

perspecta_add_plugin(learners_hmm_keypoints SOURCES node.cpp LIBRARIES hmm_keypoints_algo)
perspecta_add_plugin(learners_dtw_mean SOURCES dtw_mean_node.cpp LIBRARIES hmm_keypoints_algo)
