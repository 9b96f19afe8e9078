# foxglove_json (foxglove_json/): perspecta messages as Foxglove's JSON message types, the
# channel list of one tick and the frame tree of a recording (recording_frames), shared by sink.mcap and sink.foxglove. Each includes this file;
# the guard keeps one definition, and a filtered build (PERSPECTA_PLUGINS) of either one
# still has it. foxglove_json/ has no CMakeLists.txt of its own: it is not a plugin.
if(TARGET foxglove_json)
  return()
endif()
set(_foxglove_json ${CMAKE_CURRENT_LIST_DIR}/foxglove_json)
add_library(foxglove_json STATIC ${_foxglove_json}/foxglove_json.cpp ${_foxglove_json}/foxglove_channels.cpp
            ${_foxglove_json}/recording_frames.cpp)
target_include_directories(foxglove_json PUBLIC ${_foxglove_json}/include)
target_link_libraries(foxglove_json PUBLIC perspecta_sdk nlohmann_json::nlohmann_json)
