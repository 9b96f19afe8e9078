# File-format libraries shared by plugins and the host (core never includes a plugin).
add_subdirectory(mcap)
