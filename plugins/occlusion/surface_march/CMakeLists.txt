# occlusion.surface_march: lines of sight against the observed surface (range image of Ω).
add_library(surface_march_algo STATIC range_image.cpp surface_march.cpp surface_march_tracer.cpp)
target_include_directories(surface_march_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(surface_march_algo PUBLIC perspecta_sdk)
perspecta_add_plugin(occlusion_surface_march SOURCES node.cpp LIBRARIES surface_march_algo)
