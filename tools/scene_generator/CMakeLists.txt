# scene_generator: seeded random table scenes as scene YAML (perspecta::synthetic::generate_table_scene).
if(TARGET synthetic_world_algo)
  add_executable(scene_generator main.cpp)
  target_link_libraries(scene_generator PRIVATE synthetic_world_algo CLI11::CLI11)
endif()
