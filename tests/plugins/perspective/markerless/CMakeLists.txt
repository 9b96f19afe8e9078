# The markerless graph (configs/perspective_taking.yaml) on the paper's scenes, through the
# real `perspecta` command and plugins (issue 11 acceptance).
if(NOT PERSPECTA_BUILD_CORE OR PERSPECTA_PLUGINS)
  return()
endif()

# A test that runs `perspecta` with the built plugins.
function(markerless_test name source)
  perspecta_add_test(${name} SOURCES ${source} LIBRARIES ${ARGN})
  target_compile_definitions(${name} PRIVATE TEST_PLUGIN_DIR="")
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(${name} perspecta perspecta_all_plugins)
endfunction()

markerless_test(test_perspective_markerless test_markerless_paper_scenes.cpp)
if(TARGET synthetic_world_algo)
  markerless_test(test_perspective_markerless_generated test_markerless_generated_scenes.cpp synthetic_world_algo
                  yaml-cpp)
  # Why the estimated heads cost P: per head on the generator's development seeds 2001-2050.
  if(TARGET eval_matching)
    markerless_test(test_perspective_markerless_head_failures test_markerless_head_failures.cpp synthetic_world_algo
                    yaml-cpp eval_matching)
  endif()
endif()
# Fig. 8's focal points judged with the estimated head (issue 11 acceptance).
markerless_test(test_perspective_markerless_fig8 test_markerless_fig8.cpp)
