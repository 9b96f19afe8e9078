# perspecta_cdr: ROS 2 message definitions (ros2msg) and a generic CDR decoder driven by them.
add_library(perspecta_cdr STATIC
  src/builtin_definitions.cpp
  src/cdr_decoder.cpp
  src/cdr_encoder.cpp
  src/msg_definition.cpp
  src/value.cpp)
target_include_directories(perspecta_cdr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Header-only use of the SDK's text helpers (perspecta/data_text.hpp) for error messages.
target_include_directories(perspecta_cdr PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
