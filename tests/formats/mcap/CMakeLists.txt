# test_mcap_codecs compares the writer's codecs with zlib, zstd and lz4 themselves.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PERSPECTA_TEST_LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(PERSPECTA_TEST_ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)
perspecta_add_test(test_mcap_format
  SOURCES conformance_json.cpp test_mcap_conformance.cpp test_mcap_damage.cpp test_mcap_roundtrip.cpp test_mcap_codecs.cpp
  LIBRARIES perspecta_mcap nlohmann_json::nlohmann_json PkgConfig::PERSPECTA_TEST_LZ4 PkgConfig::PERSPECTA_TEST_ZSTD
  ZLIB::ZLIB)
