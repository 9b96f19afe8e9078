# File-format libraries shared by plugins and the host (core never includes a plugin).
add_subdirectory(mcap)
add_subdirectory(cdr)
add_subdirectory(rosbag2)
