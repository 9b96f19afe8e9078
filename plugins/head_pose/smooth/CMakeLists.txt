# head_pose.smooth: per-person smoothing of head poses over time (constant-velocity Kalman filter).
add_library(smooth_algo STATIC
  src/head_pose_smoother.cpp
  src/smooth_node.cpp)
target_include_directories(smooth_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(smooth_algo PUBLIC perspecta_sdk)

perspecta_add_plugin(head_pose_smooth SOURCES node.cpp LIBRARIES smooth_algo)
