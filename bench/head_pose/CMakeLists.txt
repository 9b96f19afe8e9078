if(TARGET forest_algo AND TARGET normalise_algo AND TARGET synthetic_world_algo AND TARGET biwi_algo)
  perspecta_add_benchmark(bench_head_pose SOURCES bench_head_pose.cpp LIBRARIES forest_algo normalise_algo
                          synthetic_world_algo biwi_algo)
endif()
