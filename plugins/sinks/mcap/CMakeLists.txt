add_library(mcap_sink_algo STATIC foxglove_json.cpp mcap_sink.cpp recording_frames.cpp ros2_messages.cpp)
target_include_directories(mcap_sink_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mcap_sink_algo PUBLIC perspecta_sdk perspecta_mcap perspecta_cdr nlohmann_json::nlohmann_json)

perspecta_add_plugin(sinks_mcap SOURCES node.cpp LIBRARIES mcap_sink_algo)
