cmake_minimum_required(VERSION 3.22)
project(perspecta VERSION 0.1.0 LANGUAGES C CXX)   # C: PCL's VTK targets need it

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(PERSPECTA_BUILD_TESTS "Build the GTest suites" ON)
option(PERSPECTA_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PERSPECTA_BUILD_CORE "Build the host runtime and the perspecta command" ON)
set(PERSPECTA_PLUGINS "" CACHE STRING "Only these plugin folders (area/name;...); empty = all")

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# AddressSanitizer + UndefinedBehaviorSanitizer for every target (scripts/test --sanitize
# builds the whole suite this way in build-sanitize; issue 16).
option(PERSPECTA_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(PERSPECTA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting glibc's 16-byte malloc alignment under ASan (__SANITIZE_ADDRESS__,
  # Eigen/src/Core/util/Memory.h) and switches to its hand-made aligned allocator, while the
  # system's PCL (not sanitized) keeps malloc: a pcl::PointCloud filled inside libpcl_filters
  # and destroyed in our code was then freed with the wrong function (ASan: heap-buffer-overflow
  # in handmade_aligned_free, InteropPcl.APclFilterRunsOnTheCloudAndComesBack). Our code keeps
  # the system libraries' choice; ASan's malloc is 16-byte aligned on x86-64 as glibc's is.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(PERSPECTA_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/lib/perspecta/plugins)
set(CMAKE_BUILD_RPATH_USE_ORIGIN ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)

# Build id: a configure-time stamp every plugin and the host carry in their descriptor.
string(TIMESTAMP PERSPECTA_BUILD_STAMP "%Y%m%dT%H%M%S" UTC)
set(PERSPECTA_BUILD_ID "${PROJECT_VERSION}-${PERSPECTA_BUILD_STAMP}" CACHE STRING "Build id in plugin descriptors")

include(GNUInstallDirs)
set(PERSPECTA_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/perspecta/plugins)
# Every in-tree plugin: `cmake --build build --target perspecta_all_plugins`.
add_custom_target(perspecta_all_plugins)
include(sdk/cmake/PerspectaPlugin.cmake)
include(cmake/PerspectaTesting.cmake)
include(fuzz/PerspectaFuzz.cmake)

if(PERSPECTA_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()

add_subdirectory(sdk)
add_subdirectory(formats)
if(PERSPECTA_BUILD_CORE)
  add_subdirectory(core)
endif()

# Every plugins/<area>/<name>/CMakeLists.txt, optionally filtered.
file(GLOB PERSPECTA_PLUGIN_LISTS RELATIVE ${CMAKE_SOURCE_DIR}/plugins ${CMAKE_SOURCE_DIR}/plugins/*/*/CMakeLists.txt)
list(SORT PERSPECTA_PLUGIN_LISTS)
foreach(list_file ${PERSPECTA_PLUGIN_LISTS})
  get_filename_component(dir ${list_file} DIRECTORY)
  if(PERSPECTA_PLUGINS AND NOT dir IN_LIST PERSPECTA_PLUGINS)
    continue()
  endif()
  add_subdirectory(plugins/${dir})
endforeach()

if(PERSPECTA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PERSPECTA_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(tools)
add_subdirectory(fuzz)
