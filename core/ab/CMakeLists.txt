# perspecta_ab: statistics, plots and report of A/B comparisons (DESIGN.md §4).
# Plain classes, independent of the rest of core: the `perspecta ab` and
# `perspecta compare` commands fill a RunMetrics and call write_report().
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)   # header-only Boost.Math (Student's t, normal)

add_library(perspecta_ab STATIC
  src/descriptive.cpp
  src/paired_t_test.cpp
  src/wilcoxon.cpp
  src/units.cpp
  src/unit_comparison.cpp
  src/permutation_test.cpp
  src/bootstrap.cpp
  src/run_metrics.cpp
  src/comparison.cpp
  src/comparison_json.cpp
  src/plot_canvas.cpp
  src/plots.cpp
  src/report_writer.cpp
  src/run_directory.cpp
  src/sweep_report.cpp)
target_include_directories(perspecta_ab PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include
  # perspecta/errors.hpp (header-only InvalidInput); no link dependency on the SDK.
  ${CMAKE_CURRENT_SOURCE_DIR}/../../sdk/include)
target_link_libraries(perspecta_ab
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE Boost::headers opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(perspecta_ab SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
