# head_pose.normalise: viewpoint normalisation around any head-pose estimator (paper A §III-D-2).
add_library(normalise_algo STATIC
  src/depth_splatting.cpp
  src/normalise_node.cpp
  src/viewpoint_normaliser.cpp)
target_include_directories(normalise_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(normalise_algo PUBLIC perspecta_sdk TBB::tbb)

perspecta_add_plugin(head_pose_normalise SOURCES node.cpp LIBRARIES normalise_algo)
