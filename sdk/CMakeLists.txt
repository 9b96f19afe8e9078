# The plugin SDK: public headers, the small library behind them, and the CMake package.
add_library(perspecta_sdk SHARED
  src/context.cpp
  src/data.cpp
  src/dataset_player.cpp
  src/harness.cpp
  src/heap.cpp
  src/messages_json.cpp
  src/names.cpp
  src/node_instance.cpp
  src/occlusion_trace_params.cpp
  src/param_binder.cpp
  src/params.cpp
  src/point_cloud.cpp
  src/sink.cpp
  src/tick.cpp
  src/spec.cpp)
add_library(perspecta::sdk ALIAS perspecta_sdk)
target_include_directories(perspecta_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(perspecta_sdk PUBLIC Eigen3::Eigen Boost::boost nlohmann_json::nlohmann_json Threads::Threads
                                    ${CMAKE_DL_LIBS})
get_filename_component(PERSPECTA_DEFAULT_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
set_source_files_properties(src/data.cpp PROPERTIES
  COMPILE_DEFINITIONS "PERSPECTA_DEFAULT_DATA_DIR=\"${PERSPECTA_DEFAULT_DATA_DIR}\"")
set_target_properties(perspecta_sdk PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1
                                               EXPORT_NAME sdk OUTPUT_NAME perspecta_sdk)
# A sanitizer build's SDK is instrumented: whatever links the installed package (a plugin
# author's test, sdk/examples/occlusion_tracer under scripts/test --sanitize) must link the
# sanitizer runtimes first ("ASan runtime does not come first" otherwise), so the exported
# target carries the flags. Install interface only: the build tree has them already.
if(PERSPECTA_SANITIZE)
  target_compile_options(perspecta_sdk INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined;-fno-omit-frame-pointer>)
  target_link_options(perspecta_sdk INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
  target_compile_definitions(perspecta_sdk INTERFACE $<INSTALL_INTERFACE:EIGEN_MALLOC_ALREADY_ALIGNED=1>)
endif()

# GTest-based helpers for plugin tests: the harness (in perspecta_sdk), the role
# conformance suites and data skips (headers under perspecta/testing/). Installed and
# exported as perspecta::testing: find_package(perspecta COMPONENTS testing).
if(NOT TARGET GTest::gtest)
  find_package(GTest QUIET)
endif()
add_library(perspecta_testing INTERFACE)
add_library(perspecta::testing ALIAS perspecta_testing)
target_link_libraries(perspecta_testing INTERFACE perspecta_sdk)
if(TARGET GTest::gtest)
  target_link_libraries(perspecta_testing INTERFACE GTest::gtest)
endif()
set_target_properties(perspecta_testing PROPERTIES EXPORT_NAME testing)

# ---- install (component `sdk`): headers, library, CMake package with perspecta_add_plugin ----
# `cmake --install <build> --component sdk` installs only this, enough to build and test a
# plugin out of tree (tests/sdk/installed_occlusion_tracer.sh).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS perspecta_sdk EXPORT perspectaTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT sdk)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(EXPORT perspectaTargets NAMESPACE perspecta:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/perspecta
        COMPONENT sdk)
# perspecta::testing in its own export set: the package loads it only where GTest is found.
if(TARGET GTest::gtest)
  install(TARGETS perspecta_testing EXPORT perspectaTestingTargets COMPONENT sdk)
  install(EXPORT perspectaTestingTargets NAMESPACE perspecta:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/perspecta
          COMPONENT sdk)
endif()
configure_package_config_file(cmake/perspectaConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/perspectaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/perspecta)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/perspectaConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/perspectaConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/perspectaConfigVersion.cmake
              cmake/PerspectaPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/perspecta COMPONENT sdk)
