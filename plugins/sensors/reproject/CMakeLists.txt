# sensor.reproject: a frame and its true heads as a virtual robot camera sees them (paper A
# §VI: the Biwi frames moved into the paper's robot camera, configs/experiments/biwi_robot_camera.yaml).
# The splatting is head_pose.normalise's (reproject_depth in normalise_algo), not a copy.
add_library(reproject_algo STATIC src/virtual_camera.cpp src/reproject_node.cpp)
target_include_directories(reproject_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(reproject_algo PUBLIC perspecta_sdk normalise_algo)

perspecta_add_plugin(sensors_reproject SOURCES node.cpp LIBRARIES reproject_algo)
