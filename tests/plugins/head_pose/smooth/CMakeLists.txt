perspecta_add_test(test_head_pose_smooth
  SOURCES test_smoother.cpp
  LIBRARIES smooth_algo)
