# Recording benchmarks (issue 18): streaming a 1 GB bag in bounded memory; the cost of sink.mcap
# in the demo; what sink.mcap computes per tick (sink only); what sink.foxglove costs the graph's
# thread per tick.
if(TARGET foxglove_sink_algo)
  find_package(Boost 1.74 REQUIRED)
  perspecta_add_benchmark(bench_foxglove_live SOURCES bench_foxglove_live.cpp
    LIBRARIES foxglove_sink_algo Boost::headers nlohmann_json::nlohmann_json)
  target_include_directories(bench_foxglove_live PRIVATE ${CMAKE_SOURCE_DIR}/tests/plugins/sinks/foxglove)
endif()
if(TARGET mcap_sink_algo)
  perspecta_add_benchmark(bench_mcap_sink SOURCES bench_mcap_sink.cpp LIBRARIES mcap_sink_algo)
endif()
if(NOT TARGET rosbag2_player_algo)
  return()
endif()
# The large bag is the one the player's tests generate (tests/plugins/sensors/rosbag2/).
set(BAG_WRITER_DIR ${CMAKE_SOURCE_DIR}/tests/plugins/sensors/rosbag2)
perspecta_add_benchmark(bench_bag_streaming SOURCES bench_bag_streaming.cpp ${BAG_WRITER_DIR}/test_bag_writer.cpp
  LIBRARIES rosbag2_player_algo perspecta_mcap perspecta_cdr PkgConfig::PERSPECTA_SQLITE3)
target_include_directories(bench_bag_streaming PRIVATE ${BAG_WRITER_DIR})
add_executable(bench_mcap_recording bench_mcap_recording.cpp)
target_link_libraries(bench_mcap_recording PRIVATE yaml-cpp)
target_compile_definitions(bench_mcap_recording PRIVATE PERSPECTA_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                        PERSPECTA_BINARY_DIR="${CMAKE_BINARY_DIR}")
