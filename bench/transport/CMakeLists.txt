# DDS between two processes against Cyclone's own ddsperf, in the same run.
if(TARGET dds_bridge)
  perspecta_add_benchmark(bench_dds_latency SOURCES bench_dds_latency.cpp LIBRARIES dds_bridge perspecta_testing)
  target_include_directories(bench_dds_latency PRIVATE ${CMAKE_SOURCE_DIR}/tests/plugins/transport/dds)
endif()
if(TARGET bench_dds_latency AND PERSPECTA_BUILD_TESTS)
  # Asserts what the benchmark can assert on a shared machine: every frame arrives (reliable
  # keep-all). Its latency figures are recorded in docs/benchmarks.md, not asserted.
  add_test(NAME bench_dds_latency_loses_nothing COMMAND bench_dds_latency --frames 30 --burst 20 --ddsperf-seconds 0)
  set_tests_properties(bench_dds_latency_loses_nothing PROPERTIES
    PASS_REGULAR_EXPRESSION "one-way, 30 Hz \\| 30 \\| 0 \\|.*as fast as possible \\| 20 \\| 0 \\|" TIMEOUT 300)
endif()
