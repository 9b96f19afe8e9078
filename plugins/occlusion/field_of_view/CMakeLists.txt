# occlusion.field_of_view: Algorithm 1 inside the person's field of view.
include(${CMAKE_CURRENT_SOURCE_DIR}/../grid_tracing.cmake)
add_library(field_of_view_algo STATIC field_of_view_tracer.cpp)
target_include_directories(field_of_view_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(field_of_view_algo PUBLIC voxel_traversal_algo)
perspecta_add_plugin(occlusion_field_of_view SOURCES node.cpp LIBRARIES field_of_view_algo)
