# tracking_experiment: trackers over the synthetic demonstrations -> docs/tracking.md, docs/images/tracking_*.png
if(NOT TARGET template_tracking_algo OR NOT TARGET synthetic_demo_algo OR NOT TARGET rgbd_object_pose_algo
   OR NOT TARGET tracking_eval_algo)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
add_executable(tracking_experiment main.cpp plot.cpp)
target_link_libraries(tracking_experiment PRIVATE perspecta_sdk perspecta_ab template_tracking_algo synthetic_demo_algo
  rgbd_object_pose_algo tracking_eval_algo CLI11::CLI11 opencv_core opencv_imgproc opencv_imgcodecs)
if(TARGET opencv_tracking_algo)
  target_link_libraries(tracking_experiment PRIVATE opencv_tracking_algo)
  target_compile_definitions(tracking_experiment PRIVATE TRACKING_EXPERIMENT_OPENCV)
endif()
if(PERSPECTA_BUILD_TESTS AND COMMAND perspecta_add_test AND TARGET perspecta)
  # TrackingTable.FullRunThroughPerspectaAb runs configs/experiments/tracking_demos.yaml and this tool.
  perspecta_add_test(test_tracking_table SOURCES test_tracking_table.cpp)
  add_dependencies(test_tracking_table perspecta perspecta_all_plugins tracking_experiment)
endif()
