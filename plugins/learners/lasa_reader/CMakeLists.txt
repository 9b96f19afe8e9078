# demos.lasa: LASA handwriting .mat files, read by the project's own bounded MAT-file
# reader (src/mat5.cpp; libmatio crashed on corrupt files, issue 16).
find_package(ZLIB REQUIRED)
include(${CMAKE_CURRENT_SOURCE_DIR}/../demonstration_source.cmake)
add_library(lasa_reader_algo STATIC src/mat5.cpp src/lasa.cpp)
target_include_directories(lasa_reader_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(lasa_reader_algo PUBLIC perspecta_sdk demonstration_source PRIVATE ZLIB::ZLIB)
perspecta_add_plugin(learners_lasa_reader SOURCES node.cpp LIBRARIES lasa_reader_algo)
