#include "perspecta/eval/visibility_eval.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace perspecta::eval {

double VisibilityCounts::accuracy() const {
  return total() ? double(tp + tn) / double(total()) : std::numeric_limits<double>::quiet_NaN();
}

VisibilityCounts& VisibilityCounts::operator+=(const VisibilityCounts& o) {
  tp += o.tp, tn += o.tn, fp += o.fp, fn += o.fn, unmatched += o.unmatched, missed += o.missed;
  return *this;
}

namespace {
std::vector<Eigen::Vector3d> noses(const VisibilityMatrix& m) {
  std::vector<Eigen::Vector3d> n;
  for (int j = 0; j < m.heads; ++j) n.push_back(m.objects > 0 ? m.at(j, 0).from_K : Eigen::Vector3d::Zero());
  return n;
}
}  // namespace

VisibilityCounts compare_visibility(const VisibilityMatrix& est, const VisibilityMatrix& truth,
                                    const HeadMatching& matching) {
  VisibilityCounts c;
  compare_entries(est, noses(est), truth, noses(truth), matching, c, [&](int j, int i, int tj, int ti) {
    const bool e = est.visible(j, i), t = truth.visible(tj, ti);
    if (e && t) ++c.tp;
    else if (!e && !t) ++c.tn;
    else if (e) ++c.fp;
    else ++c.fn;
  });
  return c;
}

void VisibilityEvaluator::configure(Spec& s) {
  s.describe(
      "Compares the visibility matrix S of an occlusion tracer with the synthetic scene's exact visibility: "
      "accuracy, confusion counts (visible = positive), unmatched and missed pairs per frame.");
  s.input<VisibilityMatrix>("visibility", "S to evaluate");
  s.input<SceneTruth>(kTruthPort, "ground truth with exact visibility");
  declare_matching(s, "estimated heads");
}

VisibilityCounts VisibilityEvaluator::compare(Context& c, const SceneTruth& truth) {
  return compare_visibility(*c.get<VisibilityMatrix>("visibility"), truth.visibility, options());
}

void VisibilityEvaluator::report(const VisibilityCounts& k, Metrics& m) const {
  m.set("accuracy", k.accuracy());
  m.set("pairs", double(k.total()));
  m.set("true_visible", double(k.tp));
  m.set("true_occluded", double(k.tn));
  m.set("false_visible", double(k.fp));
  m.set("false_occluded", double(k.fn));
  m.set("unmatched", double(k.unmatched));
  m.set("missed", double(k.missed));
}

std::optional<Metrics> VisibilityEvaluator::final_metrics(Context& c) {
  const VisibilityCounts& t = totals();
  std::ostringstream s;
  s << "visibility over " << frames() << " frames: accuracy " << t.accuracy() << " (" << (t.tp + t.tn) << "/"
    << t.total() << "), false visible " << t.fp << ", false occluded " << t.fn << ", unmatched " << t.unmatched
    << ", missed " << t.missed;
  c.log(s.str());
  return std::nullopt;
}

}  // namespace perspecta::eval
