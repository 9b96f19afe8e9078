#include "lasa_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "perspecta/ab/run_directory.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/learning/gmr.hpp"
#include "perspecta/learning/lasa.hpp"
#include "perspecta/learning/multimodal_learner.hpp"
#include "perspecta/learning/promp.hpp"
#include "perspecta/learning/trajectory_convert.hpp"
#include "perspecta/learning/trajectory_learner.hpp"

namespace perspecta::lasa {

namespace {
constexpr double kStartSigma = 1e-4;   // 0.1 mm: the start is known to the robot

}  // namespace

const std::vector<std::string>& variant_names() {
  static const std::vector<std::string> names{"hmm_keypoints",       "dtw_mean",         "gmr",
                                              "promp",               "multimodal_gmr",   "dtw_mean_from_start",
                                              "promp_from_start",    "multimodal_promp_from_start"};
  return names;
}

bool is_multi_pattern(const std::string& shape) { return shape.rfind("Multi_Models", 0) == 0; }

ShapeResult evaluate_shape(const std::filesystem::path& file, const std::vector<int>& train) {
  const std::vector<Trajectory> all = learning::read_lasa(file);
  ShapeResult s;
  s.shape = file.stem().string();
  for (std::size_t i = 0; i < all.size(); ++i) {
    const bool is_train = std::find(train.begin(), train.end(), int(i)) != train.end();
    (is_train ? s.train : s.held_out).push_back(learning::to_demonstration(all[i]));
  }
  if (s.train.empty() || s.held_out.empty())
    throw InvalidInput(file.string() + ": need training and held-out demonstrations");

  learning::MultimodalOptions multi;
  multi.model = learning::ModeModel::gmr;
  const learning::MultimodalResult modes_gmr = learning::learn_multimodal(s.train, multi);
  s.modes = int(modes_gmr.generalised.size());
  learning::MultimodalOptions single_promp;
  single_promp.model = learning::ModeModel::promp;
  single_promp.modes.max_modes = 1;
  single_promp.start_sigma = kStartSigma;
  const learning::MultimodalResult one_promp = learning::learn_multimodal(s.train, single_promp);
  learning::MultimodalOptions multi_promp = single_promp;
  multi_promp.modes.max_modes = multi.modes.max_modes;
  const learning::MultimodalResult modes_promp = learning::learn_multimodal(s.train, multi_promp);

  const learning::Demonstration hmm = learning::learn_generalised_trajectory(s.train, {}).generalised;
  const learning::Demonstration mean = learning::dtw_mean_trajectory(s.train);
  const learning::Demonstration gmr = learning::learn_gmr(s.train, {}).generalised;
  const learning::Demonstration promp = learning::learn_promp(s.train, {}).generalised;

  const std::size_t V = variant_names().size();
  s.rmse.assign(V, 0.0);
  s.rmse_per_held_out.assign(V, {});
  s.results.resize(V);
  for (std::size_t h = 0; h < s.held_out.size(); ++h) {
    const auto& ref = s.held_out[h];
    const Eigen::RowVectorXd start = ref.x.row(0);
    const std::vector<learning::Demonstration> out{hmm,
                                                   mean,
                                                   gmr,
                                                   promp,
                                                   learning::reproduce_from_start(modes_gmr, multi, start),
                                                   learning::shifted_to_start(mean, start),
                                                   learning::reproduce_from_start(one_promp, single_promp, start),
                                                   learning::reproduce_from_start(modes_promp, multi_promp, start)};
    for (std::size_t v = 0; v < V; ++v) {
      const double e = learning::compare_trajectories(out[v], ref).rmse_aligned;
      s.rmse_per_held_out[v].push_back(e);
      s.rmse[v] += e / double(s.held_out.size());
      if (h == 0) s.results[v] = out[v];
    }
  }
  return s;
}

std::vector<ShapeResult> shapes_from_ab(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  if (!ab::has_sweep_index(dir.string()))
    throw InvalidInput("--from-ab " + dir.string() + ": no " + ab::kSweepFile +
                       " (expected the folder of `perspecta ab configs/experiments/lasa_learning.yaml --out DIR`, a "
                       "sweep over the LASA files)");
  const ab::SweepIndex index = ab::read_sweep_index(dir.string());
  std::vector<ShapeResult> out;
  for (const ab::SweepRun& run : index.runs) {
    ShapeResult r;
    r.shape = fs::path(run.value).stem().string();
    std::vector<std::pair<std::string, std::string>> dirs;
    for (const std::string& v : variant_names()) {
      const fs::path vd = dir / run.folder / "variants" / v;
      if (!fs::is_directory(vd))
        throw InvalidInput("--from-ab " + dir.string() + ": " + r.shape + " has no variant " + v + " (" + vd.string() +
                           "; expected the variants of configs/experiments/lasa_learning.yaml)");
      dirs.emplace_back(v, vd.string());
    }
    const ab::RunMetrics rm = ab::load_run_directories(dirs);
    const auto final_of = [&](const std::string& v, const std::string& metric) {
      const auto& f = rm.variant(v).final_metrics;
      const auto it = f.find(metric);
      if (it == f.end())
        throw InvalidInput("--from-ab " + dir.string() + ": " + r.shape + ", variant " + v + ": no final " + metric);
      return it->second;
    };
    for (const std::string& v : variant_names()) r.rmse.push_back(final_of(v, "evaluate.rmse_aligned"));
    r.modes = int(std::lround(final_of("multimodal_gmr", "learner.modes")));
    out.push_back(std::move(r));
  }
  return out;
}

Summary summarise(const std::vector<ShapeResult>& rows) {
  const std::size_t V = variant_names().size(), baseline = 1;   // dtw_mean
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Summary s;
  std::vector<double> all(V, 0.0), single(V, 0.0), multi(V, 0.0);
  s.below_dtw_mean.assign(V, 0);
  for (const ShapeResult& r : rows) {
    if (r.rmse.size() != V)
      throw InvalidInput("LASA summary: " + r.shape + " has " + std::to_string(r.rmse.size()) + " variants, expected " +
                         std::to_string(V));
    const bool m = is_multi_pattern(r.shape);
    ++s.shapes;
    (m ? s.multi : s.single) += 1;
    for (std::size_t v = 0; v < V; ++v) {
      all[v] += r.rmse[v];
      (m ? multi : single)[v] += r.rmse[v];
      s.below_dtw_mean[v] += r.rmse[v] < r.rmse[baseline];
    }
  }
  for (std::size_t v = 0; v < V; ++v) {
    s.mean.push_back(s.shapes ? all[v] / s.shapes : nan);
    s.mean_single.push_back(s.single ? single[v] / s.single : nan);
    s.mean_multi.push_back(s.multi ? multi[v] / s.multi : nan);
    s.multi_over_single.push_back(s.mean_multi[v] / s.mean_single[v]);
  }
  return s;
}

std::string lasa_table(const std::vector<ShapeResult>& rows) {
  const auto fmt = [](double v, int decimals) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return std::string(b);
  };
  const auto& names = variant_names();
  const std::size_t V = names.size(), baseline = 1;
  std::ostringstream t;
  t << "| shape | modes |";
  for (const auto& n : names) t << " " << n << " |";
  t << "\n|---|---:|";
  for (std::size_t v = 0; v < V; ++v) t << "---:|";
  t << "\n";
  for (const auto& r : rows) {
    t << "| " << r.shape << " | " << r.modes << " |";
    for (std::size_t v = 0; v < V; ++v) t << " " << fmt(1000 * r.rmse[v], 2) << " |";
    t << "\n";
  }
  const Summary s = summarise(rows);
  const auto summary = [&](const std::string& label, const std::vector<double>& mean, int n) {
    if (n == 0) return;
    t << "| **" << label << "** (" << n << ") | |";
    for (std::size_t v = 0; v < V; ++v) t << " **" << fmt(1000 * mean[v], 2) << "** |";
    t << "\n";
  };
  summary("mean", s.mean, s.shapes);
  summary("mean, single-pattern shapes", s.mean_single, s.single);
  summary("mean, multi-pattern sets", s.mean_multi, s.multi);
  t << "| **below the DTW mean** | |";
  for (std::size_t v = 0; v < V; ++v)
    t << " " << (v == baseline ? std::string("–") : std::to_string(s.below_dtw_mean[v]) + " / " + std::to_string(s.shapes))
      << " |";
  t << "\n";
  if (s.single > 0 && s.multi > 0) {
    t << "| **multi / single-pattern mean** | |";
    for (std::size_t v = 0; v < V; ++v) t << " " << fmt(s.multi_over_single[v], 1) << "x |";
    t << "\n";
  }
  return t.str();
}

}  // namespace perspecta::lasa
