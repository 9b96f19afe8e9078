# Tracking benchmarks: frames per second per tracker at 640x480 (templates 40-80 px).
if(NOT TARGET template_tracking_algo OR NOT TARGET rgbd_object_pose_algo)
  return()
endif()
# The allocation counter is the one the tracker tests use (tests/plugins/trackers/).
set(COUNTING_ALLOCATOR_DIR ${CMAKE_SOURCE_DIR}/tests/plugins/trackers)
perspecta_add_benchmark(bench_tracking SOURCES bench_trackers.cpp ${COUNTING_ALLOCATOR_DIR}/counting_allocator.cpp
  LIBRARIES template_tracking_algo rgbd_object_pose_algo)
target_include_directories(bench_tracking PRIVATE ${COUNTING_ALLOCATOR_DIR})
if(TARGET opencv_tracking_algo)
  find_package(OpenCV REQUIRED COMPONENTS core)
  target_link_libraries(bench_tracking PRIVATE opencv_tracking_algo opencv_core)
  target_compile_definitions(bench_tracking PRIVATE PERSPECTA_BENCH_OPENCV_TRACKERS)
endif()
# The demonstration frames of docs/tracking.md (sensor.synthetic_demo's renderer).
if(TARGET synthetic_demo_algo)
  target_link_libraries(bench_tracking PRIVATE synthetic_demo_algo)
  target_compile_definitions(bench_tracking PRIVATE PERSPECTA_BENCH_DEMO_FRAMES)
endif()
