#include "perspecta/occlusion/octomap_tracer.hpp"

#include <cmath>
#include <limits>

#include <octomap/OcTree.h>

#include "perspecta/errors.hpp"

namespace perspecta::occlusion {

struct OctomapOccupancy::Impl {
  explicit Impl(double res) : tree(res) {}
  octomap::OcTree tree;
};

OctomapOccupancy::OctomapOccupancy(double leaf_m, double max_range_m) : leaf_(leaf_m), max_range_(max_range_m) {
  if (!(leaf_m > 0.0) || !std::isfinite(leaf_m))
    throw InvalidInput("octomap: leaf size must be a positive number of metres, got " + std::to_string(leaf_m));
  impl_ = std::make_unique<Impl>(leaf_m);
}
OctomapOccupancy::~OctomapOccupancy() = default;
OctomapOccupancy::OctomapOccupancy(OctomapOccupancy&&) noexcept = default;
OctomapOccupancy& OctomapOccupancy::operator=(OctomapOccupancy&&) noexcept = default;

void OctomapOccupancy::build(const std::vector<Eigen::Vector3f>& points) {
  octomap::OcTree& t = impl_->tree;
  t.clear();
  const double r2 = max_range_ > 0 ? max_range_ * max_range_ : std::numeric_limits<double>::infinity();
  octomap::KeySet keys;
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite() || double(p.squaredNorm()) > r2) continue;
    octomap::OcTreeKey k;
    if (t.coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), k)) keys.insert(k);
  }
  for (const octomap::OcTreeKey& k : keys) t.updateNode(k, true, true);
  t.updateInnerOccupancy();
}

std::size_t OctomapOccupancy::occupied_count() const {
  std::size_t n = 0;
  const octomap::OcTree& t = impl_->tree;
  for (auto it = t.begin_leafs(), end = t.end_leafs(); it != end; ++it)
    if (t.isNodeOccupied(*it)) n += std::size_t(1) << (3 * (t.getTreeDepth() - it.getDepth()));
  return n;
}

bool OctomapOccupancy::cast_ray(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double max_range,
                                Eigen::Vector3d& end) const {
  octomap::point3d e;
  const bool hit = impl_->tree.castRay(octomap::point3d(float(origin.x()), float(origin.y()), float(origin.z())),
                                       octomap::point3d(float(direction.x()), float(direction.y()), float(direction.z())),
                                       e, /*ignoreUnknownCells=*/true, max_range);
  end = Eigen::Vector3d(e.x(), e.y(), e.z());
  return hit;
}

bool OctomapOccupancy::occupied(const VoxelKey& k) const {
  const octomap::OcTree& t = impl_->tree;
  const int off = int(t.coordToKey(0.0));   // the tree's key offset (2^15 at depth 16)
  const long x = long(k.x()) + off, y = long(k.y()) + off, z = long(k.z()) + off;
  if (x < 0 || y < 0 || z < 0 || x > 65535 || y > 65535 || z > 65535) return false;
  const octomap::OcTreeNode* n = t.search(octomap::OcTreeKey(octomap::key_type(x), octomap::key_type(y), octomap::key_type(z)));
  return n && t.isNodeOccupied(n);
}

TargetVoxels OctomapOccupancy::target_voxels(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& up,
                                             double support_layer_m) const {
  return TargetVoxels([this](const VoxelKey& k) { return occupied(k); }, leaf_, centre, radius, up, support_layer_m);
}

TraceResult OctomapOccupancy::trace(const Eigen::Vector3d& from, const Eigen::Vector3d& to, const TargetVoxels* own,
                                    const TraceParams& params) const {
  TraceResult r;
  if (!from.allFinite() || !to.allFinite()) {
    r.visible = false;
    r.end = from;
    return r;
  }
  const double length = (to - from).stableNorm();   // no overflow for far ends
  const auto key_of = [this](const Eigen::Vector3d& p) {
    return VoxelKey(int(std::floor(p.x() / leaf_)), int(std::floor(p.y() / leaf_)), int(std::floor(p.z() / leaf_)));
  };
  if (length == 0.0) {
    r.end = to;
    return r;
  }
  // The tree holds no leaf beyond its key range (2^15 leaves from the origin): the walk
  // starts where the segment enters that cube, and a target outside it is never a voxel
  // (issue 16: a far end terminates at once, with the answer of the whole segment).
  const Eigen::Vector3d bound = Eigen::Vector3d::Constant(32000.0 * leaf_);
  Eigen::Vector3d start = from, stop = to;
  bool from_inside = true, target_inside = true;
  if (!std::isfinite(length) || !clip_segment_to_box(from, to, -bound, bound, start, stop, from_inside, target_inside)) {
    r.end = to;
    return r;   // the segment misses the tree: nothing occupied on it
  }
  const VoxelKey target = target_inside ? key_of(to) : VoxelKey(std::numeric_limits<int>::min(), 0, 0);
  const Eigen::Vector3d dir = (to - from) / length;
  Eigen::Vector3d origin = start;
  // Each restart leaves one head voxel behind; the clearance bounds how many there are.
  const int max_restarts = int(std::ceil(2 * params.head_clearance_m / leaf_)) * 3 + 8;
  for (int restart = 0; restart <= max_restarts; ++restart) {
    ++r.steps;
    Eigen::Vector3d end;
    const double remaining = (stop - origin).stableNorm() + params.delta_m + leaf_;
    if (!cast_ray(origin, dir, remaining, end)) {
      r.end = to;
      return r;   // nothing occupied up to the target
    }
    r.end = end;
    const VoxelKey k = key_of(end);
    // Reached: the target's voxel, within δ, past the target, or the object's own surface.
    if (k == target || (end - to).norm() < params.delta_m || (end - to).dot(dir) >= 0.0) return r;
    if ((end - from).norm() >= params.head_clearance_m) {
      r.visible = own && own->contains(k);
      return r;
    }
    // A voxel of the person's own head: continue just past it.
    double t_exit = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
      if (dir[i] == 0.0) continue;
      const double face = end[i] + (dir[i] > 0 ? 0.5 : -0.5) * leaf_;
      t_exit = std::min(t_exit, (face - from[i]) / dir[i]);
    }
    // castRay takes float coordinates: step clear of the face so the next start falls
    // in the next voxel.
    origin = from + dir * (t_exit + 1e-3 * leaf_);
  }
  r.end = to;
  return r;
}

TraceResult OctomapOccupancy::trace(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double target_radius,
                                    const TraceParams& params, const Eigen::Vector3d& up) const {
  if (!std::isfinite(target_radius)) {
    TraceResult r;
    r.visible = false;
    r.end = from;
    return r;
  }
  const TargetVoxels own = target_voxels(to, params.own_radius(target_radius), up, params.support_layer_m);
  return trace(from, to, &own, params);
}

void OctomapTracer::configure(Spec& s) {
  s.describe(
      "Level-1 perspective taking (paper A §IV) with OctoMap: an OcTree of the cloud's occupied leaves and "
      "castRay from each nose tip to each object, with the same head clearance and target reach as "
      "occlusion.voxel_traversal (a peer for A/B runs and cross-checks; slower).");
  declare_trace_params(s, o_);
}

void OctomapTracer::open(Context&) { tree_ = std::make_unique<OctomapOccupancy>(o_.leaf_m, o_.max_range_m); }

void OctomapTracer::prepare(const PointCloud& cloud) {
  if (!tree_) tree_ = std::make_unique<OctomapOccupancy>(o_.leaf_m, o_.max_range_m);
  T_cloud_K_ = cloud_from_K(cloud, "occlusion.octomap");
  own_.clear();
  up_ = cloud_up(cloud);
  tree_->build(cloud.points);
}

LineOfSight OctomapTracer::trace(const SightQuery& q) const {
  if (!tree_) throw RuntimeFailure("occlusion.octomap: trace() before prepare()");
  check_query(q, "occlusion.octomap");
  LineOfSight los;
  los.from_K = q.from_K;
  los.to_K = q.to_K;
  const Eigen::Vector3d to = T_cloud_K_ * q.to_K;
  const TargetVoxels& own = own_.get(to, o_.trace.own_radius(q.target_radius),
                                     [&] {
    return tree_->target_voxels(to, o_.trace.own_radius(q.target_radius), up_, o_.trace.support_layer_m);
  });
  const TraceResult r = tree_->trace(T_cloud_K_ * q.from_K, to, &own, o_.trace);
  los.visible = r.visible;
  los.end_K = T_cloud_K_.inverse() * r.end;
  return los;
}

}  // namespace perspecta::occlusion
