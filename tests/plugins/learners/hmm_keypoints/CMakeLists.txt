perspecta_add_test(test_learners_hmm_keypoints
  SOURCES test_discrete_hmm.cpp test_dtw.cpp test_lbg.cpp test_smoothing_spline.cpp
          test_keypoints_observations.cpp test_learner.cpp test_nodes.cpp
          test_phase_alignment.cpp
  LIBRARIES hmm_keypoints_algo)
