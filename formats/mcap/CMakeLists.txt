# perspecta_mcap: the MCAP container (https://mcap.dev/spec), written from the specification.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PERSPECTA_LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(PERSPECTA_ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)  # crc32_z (zlib1g-dev, scripts/setup)

add_library(perspecta_mcap STATIC
  src/byte_io.cpp
  src/compression.cpp
  src/crc32.cpp
  src/error.cpp
  src/record_codec.cpp
  src/stream_reader.cpp
  src/summary_reader.cpp
  src/writer.cpp)
target_include_directories(perspecta_mcap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perspecta_mcap PRIVATE PkgConfig::PERSPECTA_LZ4 PkgConfig::PERSPECTA_ZSTD ZLIB::ZLIB)
