# head_pose.forest: Fanelli et al.'s discriminative random regression forest (paper A §III-D-1).
# Reading the Biwi frames (perspecta/head_pose/biwi.hpp) is sensor.biwi's reader: a target that
# includes that header links biwi_algo (the tests, tools/train_forest, bench/head_pose).
add_library(forest_algo STATIC
  src/depth_integral.cpp
  src/forest.cpp
  src/forest_cache.cpp
  src/forest_estimator.cpp
  src/forest_io.cpp
  src/forest_node.cpp
  src/forest_trainer.cpp
  src/training_samples.cpp)
target_include_directories(forest_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(forest_algo PUBLIC perspecta_sdk)
target_compile_definitions(forest_algo PUBLIC PERSPECTA_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")

perspecta_add_plugin(head_pose_forest SOURCES node.cpp LIBRARIES forest_algo)
