# objects.tabletop: table plane, voxel clusters, person filter, learnt classifier, tracker (paper A §III-C).
add_library(tabletop_algo STATIC tabletop.cpp table_plane.cpp voxel_clusters.cpp person_filter.cpp object_tracker.cpp
  object_classifier.cpp)
target_include_directories(tabletop_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(tabletop_algo PRIVATE PERSPECTA_MODELS_DIR="${CMAKE_SOURCE_DIR}/models")
target_link_libraries(tabletop_algo PUBLIC perspecta_sdk)
perspecta_add_plugin(objects_tabletop SOURCES node.cpp LIBRARIES tabletop_algo)
