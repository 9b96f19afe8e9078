# LASA handwriting experiment: docs/learning.md table and docs/images/learning_*.png.
if(TARGET hmm_keypoints_algo AND TARGET lasa_reader_algo AND TARGET trajectory_sink_algo AND TARGET multimodal_algo)
  add_library(lasa_evaluation STATIC lasa_evaluation.cpp)
  target_include_directories(lasa_evaluation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(lasa_evaluation PUBLIC multimodal_algo hmm_keypoints_algo lasa_reader_algo perspecta_ab)
  add_executable(lasa_experiment main.cpp)
  target_link_libraries(lasa_experiment PRIVATE lasa_evaluation trajectory_sink_algo CLI11::CLI11)
  target_compile_definitions(lasa_experiment PRIVATE PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
if(TARGET lasa_evaluation AND PERSPECTA_BUILD_TESTS AND COMMAND perspecta_add_test)
  perspecta_add_test(test_lasa_table SOURCES test_lasa_table.cpp
                     LIBRARIES lasa_evaluation perspecta_ab nlohmann_json::nlohmann_json)
  if(TARGET perspecta)
    # LasaTable.FourShapesThroughPerspectaAbGiveTheTable runs configs/experiments/lasa_learning.yaml.
    add_dependencies(test_lasa_table perspecta perspecta_all_plugins lasa_experiment)
  endif()
endif()
