include(${CMAKE_CURRENT_SOURCE_DIR}/../foxglove_json.cmake)
add_library(mcap_sink_algo STATIC mcap_sink.cpp ros2_messages.cpp)
target_include_directories(mcap_sink_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mcap_sink_algo PUBLIC perspecta_sdk perspecta_mcap perspecta_cdr foxglove_json nlohmann_json::nlohmann_json)

perspecta_add_plugin(sinks_mcap SOURCES node.cpp LIBRARIES mcap_sink_algo)
