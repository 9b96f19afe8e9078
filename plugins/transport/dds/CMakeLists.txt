# dds.publish / dds.subscribe: graphs across processes on Cyclone DDS, wire-compatible with ROS 2.
# The message types are IDL (idl/), compiled by Cyclone's idlc at build time.
find_package(CycloneDDS QUIET)
if(NOT CycloneDDS_FOUND)
  message(STATUS "transport/dds: Cyclone DDS not found (cyclonedds-dev, cyclonedds-tools); dds.* plugins not built")
  return()
endif()

idlc_generate(TARGET perspecta_dds_idl
  FILES ${CMAKE_CURRENT_SOURCE_DIR}/idl/ros2_msgs.idl ${CMAKE_CURRENT_SOURCE_DIR}/idl/perspecta_msgs.idl
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/idl
  DEFAULT_EXTENSIBILITY final
  # No XTypes type information in discovery: ROS 2's middlewares match by type name, and
  # Fast DDS 2.9 does not match a writer announcing type information it cannot resolve.
  NO_TYPE_INFO)
set_target_properties(perspecta_dds_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(dds_bridge STATIC
  src/bridge_params.cpp
  src/bridge_reader.cpp
  src/bridge_writer.cpp
  src/codec_registry.cpp
  src/domain.cpp
  src/image_codec.cpp
  src/image_encoding.cpp
  src/perspecta_msgs_codecs.cpp
  src/point_cloud_codec.cpp
  src/publish_node.cpp
  src/qos.cpp
  src/rgbd_frame_codec.cpp
  src/ros_names.cpp
  src/subscribe_node.cpp)
# The generated C (type descriptors) is compiled into this library only; users get its headers.
target_include_directories(dds_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(dds_bridge PUBLIC perspecta_sdk CycloneDDS::ddsc PRIVATE perspecta_dds_idl)
set_target_properties(dds_bridge PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

perspecta_add_plugin(transport_dds_publish SOURCES publish_plugin.cpp LIBRARIES dds_bridge)
perspecta_add_plugin(transport_dds_subscribe SOURCES subscribe_plugin.cpp LIBRARIES dds_bridge)
# Cyclone's threads live until the process exits (the domain does); unloading the plugin
# and libddsc under them crashes at exit. -z nodelete keeps both loaded after dlclose.
target_link_options(perspecta_transport_dds_publish PRIVATE -Wl,-z,nodelete)
target_link_options(perspecta_transport_dds_subscribe PRIVATE -Wl,-z,nodelete)
