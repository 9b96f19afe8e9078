include(${CMAKE_CURRENT_SOURCE_DIR}/../png_writer.cmake)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

add_library(images_sink_algo STATIC scene_drawing.cpp images_sink.cpp)
target_include_directories(images_sink_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(images_sink_algo PUBLIC perspecta_sdk png_writer PRIVATE opencv_core opencv_imgproc)

perspecta_add_plugin(sinks_images SOURCES node.cpp LIBRARIES images_sink_algo)
