#include "lasa_evaluation.hpp"

#include <algorithm>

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

// The fair baseline for the "from start" variants: the DTW mean moved to the start, the
// offset fading linearly to zero at the end (every LASA shape ends at the same target).
learning::Demonstration shifted_to_start(const learning::Demonstration& d, const Eigen::RowVectorXd& start) {
  learning::Demonstration out = d;
  const Eigen::RowVectorXd offset = start - d.x.row(0);
  const Eigen::Index T = d.x.rows();
  for (Eigen::Index i = 0; i < T; ++i) out.x.row(i) += (1.0 - double(i) / double(std::max<Eigen::Index>(T - 1, 1))) * offset;
  return out;
}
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
                                                   shifted_to_start(mean, start),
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

}  // namespace perspecta::lasa
