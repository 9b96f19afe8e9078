# perspecta-head-pose-experiments: paper A Fig. 5 / Fig. 8 in simulation, Biwi frames from a robot camera.
if(TARGET forest_algo AND TARGET normalise_algo AND TARGET head_pose_eval_algo)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_executable(perspecta-head-pose-experiments main.cpp plot.cpp)
  target_link_libraries(perspecta-head-pose-experiments PRIVATE perspecta_ab forest_algo normalise_algo
                        head_pose_eval_algo CLI11::CLI11 opencv_core opencv_imgproc
                        opencv_imgcodecs)
  target_compile_definitions(perspecta-head-pose-experiments PRIVATE PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
if(TARGET perspecta-head-pose-experiments AND PERSPECTA_BUILD_TESTS AND COMMAND perspecta_add_test)
  perspecta_add_test(test_fig8_release SOURCES test_fig8_release.cpp)
  add_dependencies(test_fig8_release perspecta-head-pose-experiments)
  if(TARGET perspecta)
    # Fig8ReleaseAb runs configs/experiments/fig8_distance_release.yaml (its 1.0 m value) through `perspecta ab`.
    add_dependencies(test_fig8_release perspecta perspecta_all_plugins)
  endif()
endif()
