#include "perspecta/eval/sides_eval.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace perspecta::eval {

std::int64_t SideCounts::total() const {
  std::int64_t n = 0;
  for (const auto& r : confusion)
    for (auto v : r) n += v;
  return n;
}
std::int64_t SideCounts::correct() const { return confusion[0][0] + confusion[1][1] + confusion[2][2]; }
double SideCounts::accuracy() const {
  return total() ? double(correct()) / double(total()) : std::numeric_limits<double>::quiet_NaN();
}
double SideCounts::mean_abs_azimuth_error_deg() const {
  return azimuth_pairs ? rad2deg(abs_azimuth_error_sum / double(azimuth_pairs))
                       : std::numeric_limits<double>::quiet_NaN();
}
SideCounts& SideCounts::operator+=(const SideCounts& o) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) confusion[std::size_t(a)][std::size_t(b)] += o.confusion[std::size_t(a)][std::size_t(b)];
  abs_azimuth_error_sum += o.abs_azimuth_error_sum;
  azimuth_pairs += o.azimuth_pairs;
  unmatched += o.unmatched;
  missed += o.missed;
  return *this;
}

SideCounts compare_sides(const SideMatrix& est, const SideMatrix& truth, bool by_position,
                         const std::vector<Eigen::Vector3d>& est_noses, const std::vector<Eigen::Vector3d>& true_noses,
                         double radius_m) {
  if (by_position && (est_noses.size() != std::size_t(est.heads) || true_noses.size() != std::size_t(truth.heads)))
    throw RuntimeFailure("eval.sides: position matching needs one nose tip per head of the estimate and the truth");
  SideCounts c;
  compare_entries(est, est_noses, truth, true_noses, {by_position ? HeadPairing::position : HeadPairing::id, radius_m}, c, [&](int j, int i, int tj, int ti) {
    const std::size_t ke = std::size_t(j) * std::size_t(est.objects) + std::size_t(i);
    const std::size_t kt = std::size_t(tj) * std::size_t(truth.objects) + std::size_t(ti);
    ++c.confusion[std::size_t(truth.sides[kt])][std::size_t(est.sides[ke])];
    if (ke < est.azimuth_rad.size() && kt < truth.azimuth_rad.size()) {
      c.abs_azimuth_error_sum += std::abs(angle_difference(est.azimuth_rad[ke], truth.azimuth_rad[kt]));
      ++c.azimuth_pairs;
    }
  });
  return c;
}

void SidesEvaluator::configure(Spec& s) {
  s.describe(
      "Compares the side matrix L of a spatial judge with the synthetic scene's exact sides: accuracy, wrong "
      "judgements and the mean absolute azimuth error per frame (the confusion in the summary at the end).");
  s.input<SideMatrix>("sides", "L to evaluate");
  s.input<SceneTruth>(kTruthPort, "ground truth with exact sides");
  s.optional_input<HeadPoses>("heads", "the estimated heads behind L (needed for match: position)");
  declare_matching(s, "needs the heads input");
}

SideCounts SidesEvaluator::compare(Context& c, const SceneTruth& truth) {
  auto est = c.get<SideMatrix>("sides");
  const HeadMatching& hm = options();
  if (!hm.by_position()) return compare_sides(*est, truth.sides);
  auto heads = c.get_if<HeadPoses>("heads");
  if (!heads) throw InvalidInput(c.node_name() + ": match: position needs the `heads` input connected");
  std::vector<Eigen::Vector3d> en, tn;
  for (const auto& h : heads->heads) en.push_back(h.nose_K());
  for (const auto& h : truth.heads.heads) tn.push_back(h.nose_K());
  return compare_sides(*est, truth.sides, true, en, tn, hm.radius_m);
}

void SidesEvaluator::report(const SideCounts& k, Metrics& m) const {
  m.set("accuracy", k.accuracy());
  m.set("pairs", double(k.total()));
  m.set("correct", double(k.correct()));
  m.set("mean_abs_azimuth_error_deg", k.mean_abs_azimuth_error_deg());
  m.set("wrong", double(k.total() - k.correct()));
  m.set("unmatched", double(k.unmatched));
  m.set("missed", double(k.missed));
}

std::optional<Metrics> SidesEvaluator::final_metrics(Context& c) {
  const SideCounts& t = totals();
  std::ostringstream s;
  s << "sides over " << frames() << " frames: accuracy " << t.accuracy() << " (" << t.correct() << "/" << t.total()
    << "), mean |azimuth error| " << t.mean_abs_azimuth_error_deg() << " deg, unmatched " << t.unmatched
    << ", missed " << t.missed << "; confusion (true -> judged):";
  const char* names[] = {"left", "central", "right"};
  bool any = false;
  for (int tr = 0; tr < 3; ++tr)
    for (int e = 0; e < 3; ++e)
      if (tr != e && t.confusion[std::size_t(tr)][std::size_t(e)]) {
        s << " " << names[tr] << "->" << names[e] << " " << t.confusion[std::size_t(tr)][std::size_t(e)];
        any = true;
      }
  if (!any) s << " no mistakes";
  c.log(s.str());
  return std::nullopt;
}

}  // namespace perspecta::eval
