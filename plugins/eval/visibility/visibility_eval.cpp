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
  const std::vector<int> hm = match_heads(est.head_ids, noses(est), truth.head_ids, noses(truth), matching);
  const EntryTally tally =
      pair_entries(hm, est.object_ids, truth.heads, truth.object_ids, [&](int j, int i, int tj, int ti) {
        const bool e = est.visible(j, i), t = truth.visible(tj, ti);
        if (e && t) ++c.tp;
        else if (!e && !t) ++c.tn;
        else if (e) ++c.fp;
        else ++c.fn;
      });
  c.unmatched = tally.unmatched;
  c.missed = tally.missed;
  return c;
}

void VisibilityEvaluator::configure(Spec& s) {
  s.describe(
      "Compares the visibility matrix S of an occlusion tracer with the synthetic scene's exact visibility: "
      "accuracy, confusion counts (visible = positive), unmatched and missed pairs per frame.");
  s.input<VisibilityMatrix>("visibility", "S to evaluate");
  s.input<SceneTruth>("truth", "ground truth with exact visibility");
  s.param(match_, "match", "pair heads by id, or by nearest nose tip (estimated heads)", "id")
      .choices({"id", "position"});
  s.param(radius_m_, "match_radius_m", "largest nose-tip distance for position matching (m)", 0.3).range(0.0, 5.0);
}

void VisibilityEvaluator::open(Context&) {
  totals_ = {};
  frames_ = 0;
}

std::optional<Metrics> VisibilityEvaluator::evaluate(Context& c) {
  auto est = c.get<VisibilityMatrix>("visibility");
  auto truth = c.get<SceneTruth>("truth");
  const VisibilityCounts k = compare_visibility(*est, truth->visibility, {match_ == "position", radius_m_});
  totals_ += k;
  ++frames_;
  Metrics m;
  m.index = truth->index;
  m.set("accuracy", k.accuracy());
  m.set("pairs", double(k.total()));
  m.set("true_visible", double(k.tp));
  m.set("true_occluded", double(k.tn));
  m.set("false_visible", double(k.fp));
  m.set("false_occluded", double(k.fn));
  m.set("unmatched", double(k.unmatched));
  m.set("missed", double(k.missed));
  return m;
}

std::optional<Metrics> VisibilityEvaluator::final_metrics(Context& c) {
  std::ostringstream s;
  s << "visibility over " << frames_ << " frames: accuracy " << totals_.accuracy() << " (" << (totals_.tp + totals_.tn)
    << "/" << totals_.total() << "), false visible " << totals_.fp << ", false occluded " << totals_.fn
    << ", unmatched " << totals_.unmatched << ", missed " << totals_.missed;
  c.log(s.str());
  return std::nullopt;
}

}  // namespace perspecta::eval
