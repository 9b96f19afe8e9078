#pragma once
// The MCAP conformance suite's JSON form of records: {"type": ..., "fields": [[name, value], ...]}
// with fields sorted by name, numbers as decimal strings, bytes as arrays of decimal strings and
// maps as objects of strings.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "perspecta/mcap/records.hpp"
#include "perspecta/mcap/writer.hpp"

namespace perspecta::mcap::testing {

// nullopt-like: returns a null json for Chunk and MessageIndex, which the suite leaves out.
nlohmann::json to_conformance_json(const Record& record);
// Every record of a file as the stream reader yields it: {"records": [...]}.
nlohmann::json read_conformance_list(const std::string& path);
// Writes the data-section records of a conformance list with this project's writer, the
// features taken from the suite's feature codes ("ch", "mx", ...).
void write_conformance_list(const nlohmann::json& records, const std::set<std::string>& features,
                            const std::string& path, const std::string& compression = "");
std::set<std::string> features_of(const std::string& json_file_name);

}  // namespace perspecta::mcap::testing
