# DDS between two processes against Cyclone's own ddsperf, in the same run.
if(TARGET dds_bridge)
  perspecta_add_benchmark(bench_dds_latency SOURCES bench_dds_latency.cpp LIBRARIES dds_bridge perspecta_testing)
  target_include_directories(bench_dds_latency PRIVATE ${CMAKE_SOURCE_DIR}/tests/plugins/transport/dds)
endif()
