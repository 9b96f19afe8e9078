#include "perspecta/learning/multimodal_learner.hpp"

#include <algorithm>
#include <string>


#include "perspecta/errors.hpp"
#include "perspecta/learning/trajectory_learner.hpp"

namespace perspecta::learning {

ModeModel parse_mode_model(const std::string& name, const std::string& who) {
  if (name == "dtw_mean") return ModeModel::dtw_mean;
  if (name == "gmr") return ModeModel::gmr;
  if (name == "promp") return ModeModel::promp;
  throw InvalidInput(who + ": model '" + name + "', expected dtw_mean, gmr or promp");
}

MultimodalResult learn_multimodal(std::vector<Demonstration> demos, const MultimodalOptions& o) {
  if (o.start_sigma < 0) throw InvalidInput("learner.multimodal: start_sigma must be >= 0");
  prepare_demonstrations(demos, o.angle_columns, "learner.multimodal");
  MultimodalResult r;
  r.modes = cluster_demonstrations(demos, o.modes);
  for (const auto& members : r.modes.members) {
    std::vector<Demonstration> part;
    for (int i : members) part.push_back(demos[std::size_t(i)]);
    switch (o.model) {
      case ModeModel::dtw_mean:
        r.generalised.push_back(dtw_mean_trajectory(std::move(part), o.modes.dtw_band));
        break;
      case ModeModel::gmr: {
        GmrOptions g = o.gmr;
        g.angle_columns.clear();   // unwrapped above
        r.generalised.push_back(learn_gmr(std::move(part), g).generalised);
        break;
      }
      case ModeModel::promp: {
        PrompOptions p = o.promp;
        p.angle_columns.clear();
        r.promp.push_back(learn_promp(std::move(part), p));
        r.generalised.push_back(r.promp.back().generalised);
        break;
      }
    }
    r.generalised.back().name = "mode " + std::to_string(r.generalised.size() - 1);
  }
  return r;
}

Demonstration shifted_to_start(const Demonstration& d, const Eigen::RowVectorXd& start) {
  if (start.size() != d.x.cols())
    throw InvalidInput("shifted_to_start: the start has " + std::to_string(start.size()) + " columns, the trajectory " +
                       std::to_string(d.x.cols()));
  Demonstration out = d;
  if (d.x.rows() == 0) return out;
  const Eigen::RowVectorXd offset = start - d.x.row(0);
  const Eigen::Index T = d.x.rows();
  for (Eigen::Index i = 0; i < T; ++i)
    out.x.row(i) += (1.0 - double(i) / double(std::max<Eigen::Index>(T - 1, 1))) * offset;
  return out;
}

Demonstration reproduce_from_start(const MultimodalResult& r, const MultimodalOptions& o,
                                   const Eigen::RowVectorXd& start) {
  const int mode = nearest_start(r.generalised, start);
  if (o.model != ModeModel::promp || o.start_sigma <= 0) {
    if (!o.shift_to_start) return r.generalised[std::size_t(mode)];
    Demonstration d = shifted_to_start(r.generalised[std::size_t(mode)], start);
    d.name = "mode " + std::to_string(mode) + " moved to the start";
    return d;
  }
  Demonstration d = promp_from_start(r.promp[std::size_t(mode)], start, o.start_sigma, o.promp.output_samples);
  d.name = "mode " + std::to_string(mode) + " from start";
  return d;
}

}  // namespace perspecta::learning
