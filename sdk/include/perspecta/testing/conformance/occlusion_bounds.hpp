// Grid-free checks of an occlusion tracer on a real cloud (issue 12). A real cloud has no
// exact truth, but bounds that hold whatever the representation:
// - a line that stays farther than two voxel half-diagonals (sqrt(3) ξ) from every
//   measured point, outside the target's δ zone and the head clearance, must be visible;
// - a line through a measured point well inside the segment (0.1 m clear of both zones)
//   must be occluded.
// Beside them, the point oracle (blocked iff a measured point lies within r of the line,
// outside those zones) is reported, at r = ξ / 2.
//
// Pairs: heads at random points of the cloud's bounding box, objects at random measured
// points (all heads x all objects), plus lines from random heads continued through a
// random measured point (the diagonal of a second matrix). Heads look at their objects'
// mean, objects have radius 0. Include after defining PERSPECTA_CONFORMANCE_HELPERS_ONLY
// unless the file also instantiates the conformance suite.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/node.hpp"
#include "perspecta/testing/conformance/occlusion_tracer.hpp"
#include "perspecta/testing/harness.hpp"

namespace perspecta::testing::conformance {

struct BoundsOptions {
  double leaf_m = 0.02;             // ξ of the bounds (and of the grid tracers checked)
  double delta_m = 0.03;            // the target's zone (the tracers' δ, and their target margin)
  double head_clearance_m = 0.08;   // the head's zone
  int heads = 50, objects = 20;     // random pairs: heads x objects
  int through = 100;                // lines through a measured point
  std::uint64_t seed = 2016;
};

// A line that violates a bound: its ends (cloud frame), the measured point it was drawn
// through (must-be-occluded lines; the segment's nearest point otherwise), where the tracer
// ended it and the trace's unknown flag.
struct BoundsViolation {
  bool must_visible = false;
  Eigen::Vector3d from = Eigen::Vector3d::Zero(), through = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  bool unknown = false;
};

struct BoundsReport {
  int must_visible = 0, must_visible_violations = 0;
  int must_occluded = 0, must_occluded_violations = 0;
  int oracle_pairs = 0, oracle_agree = 0;
  std::vector<BoundsViolation> violations;
  double oracle_agreement() const { return oracle_pairs ? double(oracle_agree) / oracle_pairs : 0.0; }
};

// The nearest measured point to the segment, outside the head's and target's zones.
inline double segment_clearance(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector3d& a,
                                const Eigen::Vector3d& b, const BoundsOptions& o) {
  const Eigen::Vector3f af = a.cast<float>(), d = (b - a).cast<float>();
  const float len2 = d.squaredNorm();
  const float head2 = float(o.head_clearance_m * o.head_clearance_m), zone2 = float(o.delta_m * o.delta_m);
  const Eigen::Vector3f bf = b.cast<float>();
  float best = std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3f& p : pts) {
    const Eigen::Vector3f ap = p - af;
    const float t = len2 > 0 ? std::clamp(ap.dot(d) / len2, 0.0f, 1.0f) : 0.0f;
    const float dist2 = (ap - t * d).squaredNorm();
    if (dist2 >= best) continue;
    if (ap.squaredNorm() < head2 || (p - bf).squaredNorm() < zone2) continue;
    best = dist2;
  }
  return std::sqrt(double(best));
}

// Runs `make()` (with `params`) on the cloud and checks the bounds.
inline BoundsReport check_real_cloud_bounds(const PointCloud& cloud, const std::function<std::unique_ptr<Node>()>& make,
                                            const std::map<std::string, ParamValue>& params,
                                            const BoundsOptions& o = {}) {
  std::vector<Eigen::Vector3f> pts;
  for (const auto& p : cloud.points)
    if (p.allFinite()) pts.push_back(p);
  BoundsReport rep;
  if (pts.empty()) return rep;
  Eigen::Vector3f lo = pts.front(), hi = lo;
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  std::mt19937_64 rng(o.seed);
  const auto uniform = [&](double a, double b) { return a + (b - a) * double(rng() >> 11) * 0x1.0p-53; };
  const auto random_point = [&] {
    return Eigen::Vector3d(uniform(lo.x(), hi.x()), uniform(lo.y(), hi.y()), uniform(lo.z(), hi.z()));
  };
  const auto surface_point = [&] { return pts[std::size_t(rng() % pts.size())].cast<double>(); };
  const auto run = [&](const HeadPoses& h, const Objects& ob) {
    Harness t(make(), "tracer");
    for (const auto& [k, v] : params) t.param(k, v);
    t.open();
    t.push("cloud", std::make_shared<PointCloud>(cloud));
    t.push("heads", std::make_shared<HeadPoses>(h));
    t.push("objects", std::make_shared<Objects>(ob));
    t.tick();
    return t.output<VisibilityMatrix>("visibility");
  };
  const double clear = std::sqrt(3.0) * o.leaf_m, r = o.leaf_m / 2;
  const auto violation = [&](const LineOfSight& los, bool must_visible, const Eigen::Vector3d& through) {
    rep.violations.push_back({must_visible, los.from_K, through, los.to_K, los.end_K, los.unknown});
  };
  const auto judge = [&](const LineOfSight& los, double clearance, bool through, const Eigen::Vector3d& p) {
    if (through) {
      ++rep.must_occluded;
      rep.must_occluded_violations += los.visible;
      if (los.visible) violation(los, false, p);
      return;
    }
    if (clearance > clear) {
      ++rep.must_visible;
      rep.must_visible_violations += !los.visible;
      if (!los.visible) violation(los, true, p);
    }
    ++rep.oracle_pairs;
    rep.oracle_agree += los.visible == (clearance > r);
  };
  // Random head-object pairs.
  {
    Objects ob;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i = 0; i < o.objects; ++i) {
      ob.objects.push_back(make_object(i, "point", surface_point()));
      mean += ob.objects.back().position_R / o.objects;
    }
    HeadPoses hp;
    for (int j = 0; j < o.heads; ++j) {
      const Eigen::Vector3d nose = random_point();
      hp.heads.push_back(make_head(j, nose, (mean - nose).norm() > 1e-6 ? Eigen::Vector3d(mean - nose) : Eigen::Vector3d::UnitX()));
    }
    const auto S = run(hp, ob);
    if (!S) return rep;
    for (int j = 0; j < o.heads; ++j)
      for (int i = 0; i < o.objects; ++i)
        judge(S->at(j, i), segment_clearance(pts, hp.heads[std::size_t(j)].T_K_H.translation(),
                                             ob.objects[std::size_t(i)].position_R, o),
              false, Eigen::Vector3d::Zero());
  }
  // Lines through a measured point well inside the segment.
  {
    Objects ob;
    HeadPoses hp;
    std::vector<Eigen::Vector3d> through;
    while (int(hp.heads.size()) < o.through) {
      const Eigen::Vector3d a = random_point(), p = surface_point();
      const double k = uniform(1.3, 2.5), len = k * (p - a).norm();
      if ((p - a).norm() < o.head_clearance_m + 0.1 || (k - 1) * (p - a).norm() < o.delta_m + 0.1 || len > 20) continue;
      const Eigen::Vector3d b = a + k * (p - a);
      through.push_back(p);
      hp.heads.push_back(make_head(int(hp.heads.size()), a, b - a));
      ob.objects.push_back(make_object(int(ob.objects.size()), "beyond", b));
    }
    const auto S = run(hp, ob);
    if (!S) return rep;
    for (int j = 0; j < o.through; ++j) judge(S->at(j, j), 0.0, true, through[std::size_t(j)]);
  }
  return rep;
}

}  // namespace perspecta::testing::conformance
