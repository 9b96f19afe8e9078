# An out-of-tree occlusion tracer and its conformance test, built against the installed SDK:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<perspecta prefix> && cmake --build build
#   ctest --test-dir build
cmake_minimum_required(VERSION 3.22)
project(occlusion_tracer_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(perspecta 0.1 REQUIRED COMPONENTS testing)
perspecta_add_plugin(example_straight_line SOURCES plugin.cpp OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
include(GoogleTest)
add_executable(test_straight_line test_conformance.cpp)
target_link_libraries(test_straight_line PRIVATE perspecta::testing GTest::gtest_main)
gtest_discover_tests(test_straight_line)
