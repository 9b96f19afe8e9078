#include "perspecta/eval/perception_eval.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "perspecta/eval/matching.hpp"

namespace perspecta::eval {

namespace {
double ratio(std::int64_t a, std::int64_t b) {
  return b ? double(a) / double(b) : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

PerceptionScore& PerceptionScore::operator+=(const PerceptionScore& o) {
  frames += o.frames;
  true_heads += o.true_heads, found_heads += o.found_heads, spurious_heads += o.spurious_heads;
  angle_error_sum_deg += o.angle_error_sum_deg, yaw_error_sum_deg += o.yaw_error_sum_deg;
  true_objects += o.true_objects, found_objects += o.found_objects, spurious_objects += o.spurious_objects;
  right_labels += o.right_labels, person_parts += o.person_parts;
  frames_with_person_part += o.frames_with_person_part;
  frames_without_heads += o.frames_without_heads, frames_without_objects += o.frames_without_objects;
  entries += o.entries, s_right += o.s_right, l_right += o.l_right, p_right += o.p_right;
  central_true += o.central_true, central_right += o.central_right;
  return *this;
}
double PerceptionScore::head_detection() const { return ratio(found_heads, true_heads); }
double PerceptionScore::mean_angle_error_deg() const {
  return found_heads ? angle_error_sum_deg / double(found_heads) : std::numeric_limits<double>::quiet_NaN();
}
double PerceptionScore::mean_yaw_error_deg() const {
  return found_heads ? yaw_error_sum_deg / double(found_heads) : std::numeric_limits<double>::quiet_NaN();
}
double PerceptionScore::object_recall() const { return ratio(found_objects, true_objects); }
double PerceptionScore::object_precision() const { return ratio(found_objects, found_objects + spurious_objects); }
double PerceptionScore::label_accuracy() const { return ratio(right_labels, found_objects); }
double PerceptionScore::s_accuracy() const { return ratio(s_right, entries); }
double PerceptionScore::l_accuracy() const { return ratio(l_right, entries); }
double PerceptionScore::p_accuracy() const { return ratio(p_right, entries); }
double PerceptionScore::person_part_frame_rate() const { return ratio(frames_with_person_part, frames); }
double PerceptionScore::central_recall() const { return ratio(central_right, central_true); }

PerceptionScore score_perception(const PerceptionMatrix& P, const HeadPoses& heads, const Objects& objects,
                                 const SceneTruth& truth, const PerceptionMatching& m) {
  if (P.entries.size() != std::size_t(P.heads) * std::size_t(P.objects))
    throw RuntimeFailure("eval.perception: P has " + std::to_string(P.entries.size()) + " entries for " +
                         std::to_string(P.heads) + " heads x " + std::to_string(P.objects) + " objects");
  PerceptionScore s;
  s.frames = 1;
  s.frames_without_heads = P.heads == 0;
  s.frames_without_objects = P.objects == 0;
  const auto& th = truth.heads.heads;
  const auto& to = truth.objects.objects;
  // The estimates P was built from, by id.
  const auto est_head = index_by_id([&] {
    std::vector<int> v;
    for (const auto& h : heads.heads) v.push_back(h.id);
    return v;
  }());
  const auto est_obj = index_by_id([&] {
    std::vector<int> v;
    for (const auto& o : objects.objects) v.push_back(o.id);
    return v;
  }());
  std::vector<const HeadPose*> ph;
  std::vector<const Object*> po;
  for (int id : P.head_ids) {
    auto it = est_head.find(id);
    if (it == est_head.end())
      throw RuntimeFailure("eval.perception: P's head " + std::to_string(id) + " is not among the heads input");
    ph.push_back(&heads.heads[std::size_t(it->second)]);
  }
  for (int id : P.object_ids) {
    auto it = est_obj.find(id);
    if (it == est_obj.end())
      throw RuntimeFailure("eval.perception: P's object " + std::to_string(id) + " is not among the objects input");
    po.push_back(&objects.objects[std::size_t(it->second)]);
  }

  // Heads: nose tips in K.
  std::vector<Eigen::Vector3d> en, tn;
  for (const HeadPose* h : ph) en.push_back(h->nose_K());
  for (const HeadPose& h : th) tn.push_back(h.nose_K());
  const std::vector<int> hm = nearest_pairs(en, tn, m.head_radius_m);
  s.true_heads = std::int64_t(th.size());
  for (std::size_t j = 0; j < hm.size(); ++j) {
    if (hm[j] < 0) {
      ++s.spurious_heads;
      continue;
    }
    ++s.found_heads;
    const HeadPose& t = th[std::size_t(hm[j])];
    const Eigen::Matrix3d Rt = t.T_K_H.linear(), Re = ph[j]->T_K_H.linear();
    s.angle_error_sum_deg += rad2deg(Eigen::AngleAxisd(Rt.transpose() * Re).angle());
    // Yaw in R (the angle level 2 depends on).
    const double ye = ypr_from_rotation(heads.T_R_K.linear() * Re).x();
    const double yt = ypr_from_rotation(truth.T_R_K.linear() * Rt).x();
    s.yaw_error_sum_deg += std::abs(rad2deg(angle_difference(ye, yt)));
  }

  // Objects: centres in R.
  std::vector<Eigen::Vector3d> eo, tob;
  for (const Object* o : po) eo.push_back(o->position_R);
  for (const Object& o : to) tob.push_back(o.position_R);
  const std::vector<int> om = nearest_pairs(eo, tob, m.object_radius_m);
  s.true_objects = std::int64_t(to.size());
  for (std::size_t i = 0; i < om.size(); ++i) {
    if (om[i] >= 0) {
      ++s.found_objects;
      s.right_labels += po[i]->label == to[std::size_t(om[i])].label;
      continue;
    }
    ++s.spurious_objects;
    const Eigen::Vector2d c = eo[i].head<2>();
    for (const HeadPose& h : th) {
      const Eigen::Vector3d head_R = truth.T_R_K * h.centre_K;
      if ((head_R.head<2>() - c).norm() <= m.person_radius_m) {
        ++s.person_parts;
        break;
      }
    }
  }
  s.frames_with_person_part = s.person_parts > 0;

  // Entries. Truth of S and L: the scene's exact values for the true head and true object.
  const auto tv_h = index_by_id(truth.visibility.head_ids), tv_o = index_by_id(truth.visibility.object_ids);
  const auto ts_h = index_by_id(truth.sides.head_ids), ts_o = index_by_id(truth.sides.object_ids);
  std::vector<int> head_of_true(th.size(), -1), obj_of_true(to.size(), -1);
  for (std::size_t j = 0; j < hm.size(); ++j)
    if (hm[j] >= 0) head_of_true[std::size_t(hm[j])] = int(j);
  for (std::size_t i = 0; i < om.size(); ++i)
    if (om[i] >= 0) obj_of_true[std::size_t(om[i])] = int(i);
  auto lookup = [](const std::map<int, int>& m, int id, const char* what) {
    auto it = m.find(id);
    if (it == m.end())
      throw RuntimeFailure(std::string("eval.perception: the truth's ") + what + " lacks id " + std::to_string(id));
    return it->second;
  };
  for (std::size_t tj = 0; tj < th.size(); ++tj)
    for (std::size_t ti = 0; ti < to.size(); ++ti) {
      ++s.entries;
      const Side side = truth.sides.at(lookup(ts_h, th[tj].id, "sides"), lookup(ts_o, to[ti].id, "sides"));
      s.central_true += side == Side::central;
      const int j = head_of_true[tj], i = obj_of_true[ti];
      if (j < 0 || i < 0) continue;   // missed: wrong
      const PerceptionEntry& e = P.at(j, i);
      const bool vis = truth.visibility.visible(lookup(tv_h, th[tj].id, "visibility"),
                                                lookup(tv_o, to[ti].id, "visibility"));
      const bool sr = e.visible == vis, lr = e.side == side;
      s.s_right += sr, s.l_right += lr, s.p_right += sr && lr;
      s.central_right += lr && side == Side::central;
    }
  // Estimated entries with no true pair (a spurious head or object): wrong.
  for (std::size_t j = 0; j < hm.size(); ++j)
    for (std::size_t i = 0; i < om.size(); ++i)
      if (hm[j] < 0 || om[i] < 0) ++s.entries;
  return s;
}

Metrics to_metrics(const PerceptionScore& s, std::int64_t index) {
  Metrics m;
  m.index = index;
  m.set("head_detection", s.head_detection());
  m.set("spurious_heads", double(s.spurious_heads));
  m.set("head_angle_error_deg", s.mean_angle_error_deg());
  m.set("head_yaw_error_deg", s.mean_yaw_error_deg());
  m.set("object_recall", s.object_recall());
  m.set("object_precision", s.object_precision());
  m.set("label_accuracy", s.label_accuracy());
  m.set("spurious_objects", double(s.spurious_objects));
  m.set("person_parts", double(s.person_parts));
  m.set("person_part_frames", double(s.frames_with_person_part));
  m.set("person_part_frame_rate", s.person_part_frame_rate());
  // Why P is empty: no head, no object (per frame 0/1; final: frames).
  m.set("no_heads", double(s.frames_without_heads));
  m.set("no_objects", double(s.frames_without_objects));
  // Counts, so that figures over several runs can be summed.
  m.set("frames", double(s.frames));
  m.set("true_heads", double(s.true_heads));
  m.set("found_heads", double(s.found_heads));
  m.set("true_objects", double(s.true_objects));
  m.set("found_objects", double(s.found_objects));
  m.set("right_labels", double(s.right_labels));
  m.set("entries", double(s.entries));
  m.set("S_right", double(s.s_right));
  m.set("L_right", double(s.l_right));
  m.set("P_right", double(s.p_right));
  m.set("central_true", double(s.central_true));
  m.set("central_right", double(s.central_right));
  m.set("S_accuracy", s.s_accuracy());
  m.set("L_accuracy", s.l_accuracy());
  m.set("P_accuracy", s.p_accuracy());
  m.set("central_recall", s.central_recall());
  return m;
}

std::string summary(const PerceptionScore& s) {
  char b[1024];
  std::snprintf(b, sizeof b,
                "perception over %lld frames: heads %lld/%lld found (%lld spurious), mean angle error %.1f deg, yaw "
                "%.1f deg; objects %lld/%lld found, precision %.3f, labels %lld/%lld right, person parts %lld (in "
                "%lld frames); frames without heads %lld, without objects %lld; entries %lld: S %.3f, L %.3f, P %.3f",
                (long long)s.frames, (long long)s.found_heads, (long long)s.true_heads, (long long)s.spurious_heads,
                s.mean_angle_error_deg(), s.mean_yaw_error_deg(), (long long)s.found_objects,
                (long long)s.true_objects, s.object_precision(), (long long)s.right_labels,
                (long long)s.found_objects, (long long)s.person_parts, (long long)s.frames_with_person_part,
                (long long)s.frames_without_heads, (long long)s.frames_without_objects, (long long)s.entries,
                s.s_accuracy(), s.l_accuracy(), s.p_accuracy());
  return b;
}

void PerceptionEvaluator::configure(Spec& s) {
  s.describe(
      "Scores the perception matrix P and the heads and objects it was built from against a synthetic scene's truth: "
      "heads paired by nose tip, objects by centre; S and L judged against the exact visibility and side of the true "
      "object from the true head; missed and spurious entries count as wrong. Per frame: head detection and angle "
      "error, object recall / precision / label accuracy, person parts reported as objects (and the share of frames "
      "with one), S, L and P accuracy, and no_heads / no_objects when P is empty for want of a head or an object.");
  s.input<PerceptionMatrix>("perception", "P to score");
  s.input<HeadPoses>("heads", "the heads P was built from");
  s.input<Objects>("objects", "the objects P was built from");
  s.input<SceneTruth>("truth", "ground truth with exact visibility and sides");
  // Bound in place (their defaults are PerceptionMatching's).
  PerceptionMatching& o = m_;
  const PerceptionMatching d;
  s.param(o.head_radius_m, "head_radius_m", "largest nose-tip distance of a matched head (m)", d.head_radius_m)
      .range(0.0, 5.0);
  s.param(o.object_radius_m, "object_radius_m", "largest centre distance of a matched object (m)", d.object_radius_m)
      .range(0.0, 5.0);
  s.param(o.person_radius_m, "person_radius_m",
          "a spurious object this close (horizontally) to a true head counts as a person part (m)", d.person_radius_m)
      .range(0.0, 5.0);
}

void PerceptionEvaluator::open(Context&) { totals_ = {}; }

std::optional<Metrics> PerceptionEvaluator::evaluate(Context& c) {
  auto truth = c.get<SceneTruth>("truth");
  const PerceptionScore s =
      score_perception(*c.get<PerceptionMatrix>("perception"), *c.get<HeadPoses>("heads"),
                       *c.get<Objects>("objects"), *truth, m_);
  totals_ += s;
  return to_metrics(s, truth->index);
}

std::optional<Metrics> PerceptionEvaluator::final_metrics(Context& c) {
  c.log(summary(totals_));
  return to_metrics(totals_, -1);   // whole-run figures (marked final)
}

}  // namespace perspecta::eval
