#include "perspecta/objects/object_tracker.hpp"

#include <algorithm>

namespace perspecta::objects {

std::string ObjectTracker::Track::voted() const {
  const std::string* best = nullptr;
  double v = -1;
  for (const auto& [label, w] : votes)
    if (w > v) v = w, best = &label;   // ties: the alphabetically first (deterministic)
  return best ? *best : std::string();
}

std::vector<TrackedObject> ObjectTracker::update(const std::vector<Detection>& det) {
  std::vector<int> track_of(det.size(), -1);
  std::vector<bool> taken(tracks_.size(), false);
  // Greedy nearest pairs, closest first, among `eligible` tracks within `gate`.
  auto pair_up = [&](double gate, auto eligible) {
    struct P {
      double d;
      std::size_t e, t;
    };
    std::vector<P> ps;
    for (std::size_t e = 0; e < det.size(); ++e) {
      if (track_of[e] >= 0) continue;
      for (std::size_t t = 0; t < tracks_.size(); ++t) {
        if (taken[t] || !eligible(det[e], tracks_[t])) continue;
        const double d = (det[e].position_R - tracks_[t].position).norm();
        if (d <= gate) ps.push_back({d, e, t});
      }
    }
    std::sort(ps.begin(), ps.end(), [](const P& a, const P& b) {
      return a.d < b.d || (a.d == b.d && (a.e < b.e || (a.e == b.e && a.t < b.t)));
    });
    for (const P& p : ps)
      if (track_of[p.e] < 0 && !taken[p.t]) track_of[p.e] = int(p.t), taken[p.t] = true;
  };
  pair_up(o_.gate_m, [&](const Detection&, const Track& t) { return t.last_seen == frame_ - 1; });
  pair_up(o_.reentry_m, [&](const Detection& d, const Track& t) { return t.last_seen < frame_ - 1 && t.voted() == d.label; });

  std::vector<TrackedObject> out(det.size());
  for (std::size_t e = 0; e < det.size(); ++e) {
    if (track_of[e] < 0) {
      Track t;
      t.id = next_id_++;
      tracks_.push_back(t);
      taken.push_back(true);
      track_of[e] = int(tracks_.size()) - 1;
    }
    Track& t = tracks_[std::size_t(track_of[e])];
    t.position = det[e].position_R;
    t.radius = det[e].radius;
    t.votes[det[e].label] += det[e].confidence > 0 ? det[e].confidence : 1e-6;
    t.last_seen = frame_;
    double total = 0;
    for (const auto& v : t.votes) total += v.second;
    out[e].id = t.id;
    out[e].label = t.voted();
    out[e].label_share = t.votes[out[e].label] / total;
  }
  ++frame_;
  return out;
}

std::vector<RememberedObject> ObjectTracker::remembered(
    const std::function<bool(const Eigen::Vector3d&, double)>& hidden) const {
  std::vector<RememberedObject> out;
  const std::int64_t now = frame_ - 1;   // the frame of the last update()
  for (const Track& t : tracks_) {
    const std::int64_t unseen = now - t.last_seen;
    if (unseen < 1 || unseen > o_.remember_frames || !hidden(t.position, t.radius)) continue;
    out.push_back({t.id, t.voted(), t.position, t.radius, int(unseen)});
  }
  return out;
}

}  // namespace perspecta::objects
