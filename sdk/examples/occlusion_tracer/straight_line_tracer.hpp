// example.straight_line: a cloud point within radius_m of the line of sight blocks it (Algorithm 1
// by brute force), except by the SDK's trace rules: the person's own head, the target's δ zone and surface.
#pragma once
#include <algorithm>
#include <limits>
#include <vector>
#include <perspecta/roles/occlusion_trace_params.hpp>

class StraightLineTracer : public perspecta::OcclusionTracer {
 public:
  void prepare(const perspecta::PointCloud& cloud) override {
    const Eigen::Isometry3d T_K_cloud = perspecta::cloud_from_K(cloud, "example.straight_line").inverse();
    points_K_.clear();
    for (const Eigen::Vector3f& p : cloud.points)
      if (p.allFinite()) points_K_.push_back(T_K_cloud * p.cast<double>());
  }
  perspecta::LineOfSight trace(const perspecta::SightQuery& q) const override {
    perspecta::check_query(q, "example.straight_line");
    perspecta::LineOfSight los{true, q.from_K, q.to_K, q.to_K};
    const double length = (q.to_K - q.from_K).stableNorm();   // no overflow for ends at 1e300 m
    if (length <= rules_.delta_m) return los;
    const Eigen::Vector3d u = (q.to_K - q.from_K) / length;
    const double own = std::max(rules_.delta_m, rules_.own_radius(q.target_radius));
    double first = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p : points_K_) {
      const double along = (p - q.from_K).dot(u);
      if (along < 0 || (q.to_K - p).dot(u) < 0 || along >= first) continue;   // off the segment, or farther
      if ((p - q.from_K).norm() <= rules_.head_clearance_m || (p - q.to_K).norm() <= own) continue;
      // Distance to the line, from the nearer end (exact when the other end is far away).
      const Eigen::Vector3d& e = (p - q.from_K).squaredNorm() < (p - q.to_K).squaredNorm() ? q.from_K : q.to_K;
      if ((p - e).cross(u).norm() > radius_m_) continue;
      first = along;
      los.visible = false;
      los.end_K = e + (p - e).dot(u) * u;
    }
    return los;
  }
 protected:
  void configure(perspecta::Spec& s) override {
    s.describe("Occlusion by brute force: a cloud point within radius_m of the line of sight blocks it.");
    perspecta::declare_trace_params(s, rules_);
    s.param(radius_m_, "radius_m", "a point this close to the line of sight blocks it", 0.01).range(0.0, 1.0);
  }
 private:
  perspecta::TraceParams rules_;
  double radius_m_ = 0.01;
  std::vector<Eigen::Vector3d> points_K_;
};
