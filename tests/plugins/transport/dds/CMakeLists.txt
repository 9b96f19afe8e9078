if(NOT TARGET dds_bridge)
  return()
endif()
perspecta_add_test(test_transport_dds_names SOURCES test_ros_names.cpp LIBRARIES dds_bridge)
perspecta_add_test(test_transport_dds_roundtrip SOURCES test_bridge_roundtrip.cpp LIBRARIES dds_bridge)
perspecta_add_test(test_transport_dds_bad_input SOURCES test_bad_input.cpp LIBRARIES dds_bridge)

# The multi-process tests: dds_peer processes in a network namespace the test creates.
add_executable(dds_peer dds_peer.cpp)
target_link_libraries(dds_peer PRIVATE dds_bridge perspecta_testing nlohmann_json::nlohmann_json)
perspecta_add_test(test_transport_dds_multiprocess SOURCES test_multiprocess.cpp LIBRARIES nlohmann_json::nlohmann_json)
target_compile_definitions(test_transport_dds_multiprocess PRIVATE DDS_PEER_PATH="$<TARGET_FILE:dds_peer>")
add_dependencies(test_transport_dds_multiprocess dds_peer)

# A split graph (process:, perspecta launch) against the one-process run.
perspecta_add_test(test_transport_dds_split SOURCES test_split_run.cpp LIBRARIES yaml-cpp nlohmann_json::nlohmann_json)

# Cross-vendor interop with eProsima Fast DDS (libfastrtps-dev, libfastcdr-dev).
find_package(fastrtps QUIET)
find_package(fastcdr QUIET)
if(fastrtps_FOUND AND fastcdr_FOUND AND PERSPECTA_BUILD_TESTS)
  add_executable(fastdds_image_peer interop/fastdds_image_peer.cpp)
  target_link_libraries(fastdds_image_peer PRIVATE fastrtps fastcdr)
  perspecta_add_test(test_transport_dds_interop SOURCES test_fastdds_interop.cpp LIBRARIES dds_bridge nlohmann_json::nlohmann_json)
  target_compile_definitions(test_transport_dds_interop PRIVATE FASTDDS_PEER_PATH="$<TARGET_FILE:fastdds_image_peer>")
  add_dependencies(test_transport_dds_interop fastdds_image_peer)
else()
  message(STATUS "transport/dds: Fast DDS not found (libfastrtps-dev); the interop test is not built")
endif()
