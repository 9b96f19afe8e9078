# sensor_image_files: checked decoding of the PNG and JPEG files of RGB-D datasets (no plugin;
# linked by sensors/tum_rgbd and sensors/icl_nuim). Those folders add this one themselves when
# PERSPECTA_PLUGINS leaves it out, so the guard keeps a second inclusion harmless.
if(TARGET sensor_image_files)
  return()
endif()
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(ZLIB REQUIRED)
add_library(sensor_image_files STATIC image_layout.cpp image_files.cpp)
target_include_directories(sensor_image_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sensor_image_files PUBLIC perspecta_sdk PRIVATE opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB)
