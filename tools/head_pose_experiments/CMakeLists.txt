# perspecta-head-pose-experiments: paper A Fig. 5 / Fig. 8 in simulation, Biwi frames from a robot camera.
if(TARGET forest_algo AND TARGET normalise_algo AND TARGET head_pose_eval_algo AND TARGET synthetic_world_algo)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  add_library(fig8_statistics STATIC fig8_statistics.cpp)
  target_include_directories(fig8_statistics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fig8_statistics PUBLIC perspecta_ab)
  add_executable(perspecta-head-pose-experiments main.cpp plot.cpp)
  target_link_libraries(perspecta-head-pose-experiments PRIVATE fig8_statistics forest_algo normalise_algo
                        head_pose_eval_algo synthetic_world_algo CLI11::CLI11 opencv_core opencv_imgproc
                        opencv_imgcodecs)
  target_compile_definitions(perspecta-head-pose-experiments PRIVATE PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
if(TARGET fig8_statistics AND PERSPECTA_BUILD_TESTS AND COMMAND perspecta_add_test)
  perspecta_add_test(test_fig8_statistics SOURCES test_fig8_statistics.cpp test_fig8_release.cpp
                     LIBRARIES fig8_statistics)
  add_dependencies(test_fig8_statistics perspecta-head-pose-experiments)
  if(TARGET perspecta)
    # Fig8ReleaseAb runs configs/experiments/fig8_release_1m.yaml through `perspecta ab`.
    add_dependencies(test_fig8_statistics perspecta perspecta_all_plugins)
  endif()
endif()
