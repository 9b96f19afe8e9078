if(NOT TARGET synthetic_world_algo)
  return()
endif()
perspecta_add_test(test_scene_generator SOURCES test_scene_generator.cpp LIBRARIES synthetic_world_algo)
