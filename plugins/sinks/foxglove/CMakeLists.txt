# sink.foxglove: the Foxglove WebSocket protocol on Boost.Beast (header-only; its headers are
# included by foxglove_server.cpp alone).
include(${CMAKE_CURRENT_SOURCE_DIR}/../foxglove_json.cmake)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
add_library(foxglove_sink_algo STATIC foxglove_server.cpp foxglove_sink.cpp)
target_include_directories(foxglove_sink_algo PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(foxglove_sink_algo PUBLIC perspecta_sdk foxglove_json PRIVATE Boost::headers Threads::Threads
                      nlohmann_json::nlohmann_json)

perspecta_add_plugin(sinks_foxglove SOURCES node.cpp LIBRARIES foxglove_sink_algo)
