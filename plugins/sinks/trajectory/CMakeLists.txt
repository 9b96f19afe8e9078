# sink.trajectory: generalised trajectory as CSV / YAML and a PNG plot (OpenCV drawing).
include(${CMAKE_CURRENT_SOURCE_DIR}/../png_writer.cmake)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(trajectory_sink_algo STATIC src/trajectory_plot.cpp src/trajectory_sink.cpp)
target_include_directories(trajectory_sink_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(trajectory_sink_algo PUBLIC perspecta_sdk png_writer PRIVATE opencv_core opencv_imgproc yaml-cpp)
perspecta_add_plugin(sinks_trajectory SOURCES node.cpp LIBRARIES trajectory_sink_algo)
