# perspecta_rosbag2: ROS 2 bags (.mcap and sqlite3 .db3, metadata.yaml) as topics and CDR messages.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PERSPECTA_SQLITE3 REQUIRED IMPORTED_TARGET GLOBAL sqlite3)
add_library(perspecta_rosbag2 STATIC
  src/bag_info.cpp
  src/bag_reader.cpp
  src/db3_storage.cpp
  src/mcap_storage.cpp)
target_include_directories(perspecta_rosbag2 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perspecta_rosbag2 PUBLIC perspecta_mcap perspecta_cdr PRIVATE PkgConfig::PERSPECTA_SQLITE3 yaml-cpp)
# Header-only use of the SDK's text helpers (perspecta/data_text.hpp) for error messages.
target_include_directories(perspecta_rosbag2 PRIVATE ${PROJECT_SOURCE_DIR}/sdk/include)
