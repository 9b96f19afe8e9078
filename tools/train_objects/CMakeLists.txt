# perspecta-train-objects: learns objects.tabletop's classifier (models/objects.json) from rendered tables.
if(TARGET tabletop_algo AND TARGET synthetic_world_algo AND TARGET eval_matching)
  add_library(object_training_tables STATIC training_tables.cpp diagnose.cpp)
  target_include_directories(object_training_tables PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(object_training_tables PUBLIC tabletop_algo synthetic_world_algo eval_matching)
  add_executable(perspecta-train-objects main.cpp)
  target_link_libraries(perspecta-train-objects PRIVATE object_training_tables CLI11::CLI11)
endif()
