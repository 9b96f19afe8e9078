# demos.csv: demonstrations from CSV files.
include(${CMAKE_CURRENT_SOURCE_DIR}/../demonstration_source.cmake)
add_library(csv_reader_algo STATIC src/csv_demonstrations.cpp)
target_include_directories(csv_reader_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(csv_reader_algo PUBLIC perspecta_sdk demonstration_source)
perspecta_add_plugin(learners_csv_reader SOURCES node.cpp LIBRARIES csv_reader_algo)
