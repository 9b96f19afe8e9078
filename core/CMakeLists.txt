# The host runtime (library) and the `perspecta` command.
add_subdirectory(ab)

add_library(perspecta_core STATIC
  src/ab_runner.cpp
  src/child_processes.cpp
  src/cli/bag_command.cpp
  src/commands.cpp
  src/config_check.cpp
  src/describe.cpp
  src/diagnostics.cpp
  src/distributed.cpp
  src/executor.cpp
  src/graph_loader.cpp
  src/plugin_registry.cpp
  src/process_split.cpp
  src/variant_merge.cpp
  src/yaml_lint.cpp)
target_include_directories(perspecta_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perspecta_core PUBLIC perspecta_sdk perspecta_ab yaml-cpp Boost::filesystem TBB::tbb CLI11::CLI11
                                     nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS}
                                     PRIVATE perspecta_rosbag2)
# Absolute paths only on the two sources that use them, so that ccache serves every other
# object of the core to another clone of the same code.
set_source_files_properties(src/plugin_registry.cpp PROPERTIES
  COMPILE_DEFINITIONS PERSPECTA_BUILD_PLUGIN_DIR="${PERSPECTA_PLUGIN_OUTPUT_DIR}")
set_source_files_properties(src/executor.cpp PROPERTIES
  COMPILE_DEFINITIONS PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(perspecta src/cli/main.cpp)
target_link_libraries(perspecta PRIVATE perspecta_core)
# Plugins are loaded with RTLD_LOCAL; they resolve the SDK library the host already loaded.
set_target_properties(perspecta PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

install(TARGETS perspecta RUNTIME DESTINATION bin)
