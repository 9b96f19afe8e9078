// eval.perception's whole-run figures (metrics.jsonl lines of node `evaluate` marked final).
#pragma once

#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "../../../core/cli_runner.hpp"

namespace perspecta_test {

inline std::map<std::string, double> final_metrics(const std::filesystem::path& run, const std::string& node = "evaluate") {
  std::map<std::string, double> v;
  std::istringstream m(slurp(run / "metrics.jsonl"));
  for (std::string line; std::getline(m, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j["node"] == node && j.value("final", false) && !j["value"].is_null())
      v[j["metric"].get<std::string>()] = j["value"].get<double>();
  }
  return v;
}

}  // namespace perspecta_test
