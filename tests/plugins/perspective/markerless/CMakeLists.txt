# The markerless graph (configs/perspective_taking.yaml) on the paper's scenes, through the
# real `perspecta` command and plugins (issue 11 acceptance).
if(PERSPECTA_BUILD_CORE AND NOT PERSPECTA_PLUGINS)
  perspecta_add_test(test_perspective_markerless SOURCES test_markerless_paper_scenes.cpp)
  target_compile_definitions(test_perspective_markerless PRIVATE TEST_PLUGIN_DIR="")
  target_link_libraries(test_perspective_markerless PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_perspective_markerless perspecta perspecta_all_plugins)
endif()
if(PERSPECTA_BUILD_CORE AND NOT PERSPECTA_PLUGINS AND TARGET synthetic_world_algo)
  perspecta_add_test(test_perspective_markerless_generated SOURCES test_markerless_generated_scenes.cpp
    LIBRARIES synthetic_world_algo)
  target_compile_definitions(test_perspective_markerless_generated PRIVATE TEST_PLUGIN_DIR="")
  target_link_libraries(test_perspective_markerless_generated PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_perspective_markerless_generated perspecta perspecta_all_plugins)
endif()
# Fig. 8's focal points judged with the estimated head (issue 11 acceptance).
if(PERSPECTA_BUILD_CORE AND NOT PERSPECTA_PLUGINS)
  perspecta_add_test(test_perspective_markerless_fig8 SOURCES test_markerless_fig8.cpp)
  target_compile_definitions(test_perspective_markerless_fig8 PRIVATE TEST_PLUGIN_DIR="")
  target_link_libraries(test_perspective_markerless_fig8 PRIVATE nlohmann_json::nlohmann_json)
  add_dependencies(test_perspective_markerless_fig8 perspecta perspecta_all_plugins)
endif()
