# The checked PNG/JPEG decoding shared with the other RGB-D readers (added here when
# PERSPECTA_PLUGINS leaves its folder out).
if(NOT TARGET sensor_image_files)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../image_files ${CMAKE_CURRENT_BINARY_DIR}/image_files)
endif()

add_library(tum_rgbd_algo STATIC tum_rgbd_reader.cpp tum_rgbd_player.cpp)
target_include_directories(tum_rgbd_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tum_rgbd_algo PUBLIC perspecta_sdk sensor_image_files)

perspecta_add_plugin(sensors_tum_rgbd SOURCES node.cpp LIBRARIES tum_rgbd_algo)
