# eval.perception: P (and the heads and objects it was built from) against a synthetic scene's truth.
include(${CMAKE_CURRENT_SOURCE_DIR}/../matching.cmake)
add_library(perception_eval_algo STATIC perception_eval.cpp)
target_include_directories(perception_eval_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perception_eval_algo PUBLIC perspecta_sdk eval_matching)
perspecta_add_plugin(eval_perception SOURCES node.cpp LIBRARIES perception_eval_algo)
