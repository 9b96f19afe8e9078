perspecta_add_test(test_mcap_format
  SOURCES conformance_json.cpp test_mcap_conformance.cpp test_mcap_damage.cpp test_mcap_roundtrip.cpp
  LIBRARIES perspecta_mcap nlohmann_json::nlohmann_json)
