# eval_matching (matching/): how the evaluators pair an estimate with the truth (heads by id or
# nearest nose tip, objects by id or nearest centre) and walk the paired head x object entries,
# shared by eval.visibility, eval.sides and eval.perception, and the evaluator of one S or L
# matrix against a scene's truth (matrix_evaluator.hpp: eval.visibility, eval.sides). Each
# includes this file; the guard keeps one definition, and a filtered build (PERSPECTA_PLUGINS)
# of any one of them still has it. matching/ has no CMakeLists.txt of its own: it is not a plugin.
if(TARGET eval_matching)
  return()
endif()
set(_matching ${CMAKE_CURRENT_LIST_DIR}/matching)
add_library(eval_matching STATIC ${_matching}/matching.cpp)
target_include_directories(eval_matching PUBLIC ${_matching}/include)
target_link_libraries(eval_matching PUBLIC perspecta_sdk)
