# OpenCV for reading the plots back (imported targets are directory-scoped).
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
perspecta_add_test(test_ab
  SOURCES
    test_descriptive.cpp
    test_paired_t_test.cpp
    test_wilcoxon.cpp
    test_units.cpp
    test_run_metrics.cpp
    test_comparison.cpp
    test_plots.cpp
    test_report_writer.cpp
    test_run_directory.cpp
  LIBRARIES perspecta_ab opencv_core opencv_imgcodecs)
if(TARGET test_ab)
  # The plot tests also check the internal axis helpers (core/ab/src/plot_canvas.hpp).
  target_include_directories(test_ab PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../../core/ab/src)
  target_include_directories(test_ab SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
