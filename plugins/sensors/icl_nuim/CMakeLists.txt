# The checked PNG/JPEG decoding shared with the other RGB-D readers (added here when
# PERSPECTA_PLUGINS leaves its folder out).
if(NOT TARGET sensor_image_files)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../image_files ${CMAKE_CURRENT_BINARY_DIR}/image_files)
endif()

add_library(icl_nuim_algo STATIC icl_nuim_reader.cpp icl_nuim_player.cpp)
target_include_directories(icl_nuim_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(icl_nuim_algo PUBLIC perspecta_sdk PRIVATE sensor_image_files)

perspecta_add_plugin(sensors_icl_nuim SOURCES node.cpp LIBRARIES icl_nuim_algo)
