// The papers' experiments as graphs (issue 15): every config under configs/experiments/
// runs through the real `perspecta ab`, and each headline figure its docs report is
// asserted here at its measured level. The runs are deterministic (seeded sources, the
// ab recording replayed into every variant): two runs gave identical reports, so the
// tolerances only absorb the rounding of the printed tables. Tests that need
// ${PERSPECTA_DATA} skip, naming the folder, when it is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <nlohmann/json.hpp>

#include "../core/cli_runner.hpp"
#include "perspecta/data.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const fs::path kExperiments = fs::path(PERSPECTA_SOURCE_DIR) / "configs" / "experiments";

// `perspecta ab configs/experiments/<name>.yaml <extra>`; returns report.json.
nlohmann::json run_ab(const std::string& name, const std::string& extra = "") {
  const auto dir = perspecta_test::temp_dir("exp-" + name);
  const auto r = run_perspecta("ab " + (kExperiments / (name + ".yaml")).string() + " " + extra + " --quiet --out " +
                                   (dir / "ab").string(),
                               false);
  EXPECT_EQ(r.exit_code, 0) << r.err << r.out;
  if (r.exit_code != 0) return nlohmann::json();
  auto report = nlohmann::json::parse(slurp(dir / "ab" / "report" / "report.json"));
  fs::remove_all(dir);
  return report;
}

// Mean of a per-frame metric ("node.metric") of one variant.
double mean_of(const nlohmann::json& report, const std::string& metric, const std::string& variant) {
  const auto& v = report["metrics"][metric]["per_variant"][variant];
  if (v.is_null() || v["mean"].is_null()) {
    ADD_FAILURE() << "no mean of " << metric << " for " << variant;
    return NAN;
  }
  return v["mean"].get<double>();
}

}  // namespace
