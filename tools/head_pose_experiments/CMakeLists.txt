# perspecta-head-pose-experiments: tabulates the ab runs of paper A's Fig. 5 / Fig. 8 in simulation
# (fig8_distance_*.yaml) and of the Biwi frames from a robot camera (biwi_robot_camera.yaml).
if(TARGET perspecta_ab)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_executable(perspecta-head-pose-experiments main.cpp plot.cpp)
  target_link_libraries(perspecta-head-pose-experiments PRIVATE perspecta_ab CLI11::CLI11 opencv_core opencv_imgproc
                        opencv_imgcodecs)
endif()
if(TARGET perspecta-head-pose-experiments AND PERSPECTA_BUILD_TESTS AND COMMAND perspecta_add_test)
  perspecta_add_test(test_fig8_release SOURCES test_fig8_release.cpp)
  add_dependencies(test_fig8_release perspecta-head-pose-experiments)
  if(TARGET perspecta)
    # Fig8ReleaseAb runs configs/experiments/fig8_distance_release.yaml (its 1.0 m value) through `perspecta ab`;
    # BiwiRobotCamera runs configs/experiments/biwi_robot_camera.yaml.
    add_dependencies(test_fig8_release perspecta perspecta_all_plugins)
  endif()
endif()
