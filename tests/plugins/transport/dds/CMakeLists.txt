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
