perspecta_add_test(test_head_pose_normalise
  SOURCES test_splatting.cpp test_normaliser.cpp test_normalise_node.cpp
  LIBRARIES normalise_algo forest_algo biwi_algo)
