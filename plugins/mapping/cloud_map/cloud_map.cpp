#include "perspecta/mapping/cloud_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/common/common.h>
#include <pcl/registration/gicp.h>

#include "perspecta/errors.hpp"

namespace perspecta::mapping {

namespace {
constexpr std::int64_t kOffset = std::int64_t(1) << 20;   // keys within +-2^20 voxels per axis

pcl::PointCloud<pcl::PointXYZ>::Ptr thinned(const std::vector<Eigen::Vector3f>& pts, const Eigen::Isometry3d& T,
                                            double leaf) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr raw(new pcl::PointCloud<pcl::PointXYZ>);
  raw->reserve(pts.size());
  const Eigen::Isometry3f Tf = T.cast<float>();
  for (const auto& p : pts)
    if (p.allFinite()) {
      const Eigen::Vector3f q = Tf * p;
      raw->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    }
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(raw);
  vg.setLeafSize(float(leaf), float(leaf), float(leaf));
  vg.filter(*out);
  return out;
}
}  // namespace

void CloudMap::VoxelIndex::grow(std::size_t capacity) {
  std::size_t cap = 16;
  while (cap < capacity) cap *= 2;
  if (cap <= slots_.size()) return;
  std::vector<Slot> old(cap);
  old.swap(slots_);
  int bits = 0;
  while ((std::size_t(1) << bits) < cap) ++bits;
  shift_ = 64 - bits;
  const std::size_t mask = cap - 1;
  for (const Slot& o : old) {
    if (o.cell == kEmpty) continue;
    std::size_t j = slot(o.key);
    while (slots_[j].cell != kEmpty) j = (j + 1) & mask;
    slots_[j] = o;
  }
}

void CloudMap::VoxelIndex::reserve(std::size_t n) { grow(2 * n); }

void CloudMap::VoxelIndex::clear() {
  std::fill(slots_.begin(), slots_.end(), Slot{});
  size_ = 0;
}

std::uint32_t CloudMap::VoxelIndex::find_or_insert(std::int64_t key, std::uint32_t fresh, bool& inserted) {
  if (2 * (size_ + 1) > slots_.size()) grow(2 * (size_ + 1));   // at most half full
  const std::size_t mask = slots_.size() - 1;
  for (std::size_t j = slot(key);; j = (j + 1) & mask) {
    Slot& s = slots_[j];
    if (s.cell == kEmpty) {
      s.key = key;
      s.cell = fresh;
      ++size_;
      inserted = true;
      return fresh;
    }
    if (s.key == key) {
      inserted = false;
      return s.cell;
    }
  }
}

CloudMap::CloudMap(CloudMapParams p) : p_(p) {
  if (!(p_.leaf_m > 0)) throw InvalidInput("mapping.cloud_map: leaf_m must be > 0");
  if (p_.max_points == 0) throw InvalidInput("mapping.cloud_map: max_points must be > 0");
  inv_leaf_ = 1.0 / p_.leaf_m;
}
CloudMap::~CloudMap() = default;

namespace {
// The voxel of a point: floor(v / leaf) per axis without the libm call (the same integer for
// every finite value in range), packed into 21 bits each. Inline: it runs once per point.
inline std::int64_t voxel_key(const Eigen::Vector3f& p, double inv_leaf) {
  const auto k = [inv_leaf](float v) {
    const double x = double(v) * inv_leaf;
    const std::int64_t t = std::int64_t(x);
    return t - std::int64_t(x < double(t)) + kOffset;
  };
  return (k(p.x()) << 42) | (k(p.y()) << 21) | k(p.z());
}
}  // namespace

std::int64_t CloudMap::key(const Eigen::Vector3f& p) const { return voxel_key(p, inv_leaf_); }

Eigen::Isometry3d CloudMap::refine(const std::vector<Eigen::Vector3f>& points_K, const Eigen::Isometry3d& guess) const {
  // The source: the frame's points within the ICP range (depth noise grows with the square
  // of the range), placed by the guess. The target: the map around them.
  std::vector<Eigen::Vector3f> near;
  near.reserve(points_K.size());
  const float r2 = p_.icp_range_m > 0 ? float(p_.icp_range_m * p_.icp_range_m) : INFINITY;
  for (const auto& p : points_K)
    if (p.allFinite() && p.squaredNorm() <= r2) near.push_back(p);
  auto source = thinned(near, guess, p_.icp_leaf_m);
  if (source->size() < 50) return guess;
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(*source, lo, hi);
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(float(4 * p_.icp_max_distance_m));
  std::vector<Eigen::Vector3f> around;
  for (const Cell& c : cells_) {
    const Eigen::Vector3f q = c.sum / float(c.count);
    if ((q.array() >= lo.head<3>().array() - margin.array()).all() &&
        (q.array() <= hi.head<3>().array() + margin.array()).all())
      around.push_back(q);
  }
  auto target = thinned(around, Eigen::Isometry3d::Identity(), p_.icp_leaf_m);
  if (target->size() < 50) return guess;
  pcl::GeneralizedIterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource(source);
  icp.setInputTarget(target);
  icp.setMaxCorrespondenceDistance(p_.icp_max_distance_m);
  icp.setMaximumIterations(p_.icp_iterations);
  icp.setTransformationEpsilon(1e-8);
  icp.setEuclideanFitnessEpsilon(1e-10);
  pcl::PointCloud<pcl::PointXYZ> aligned;
  icp.align(aligned);
  if (!icp.hasConverged()) return guess;
  const Eigen::Isometry3d delta(icp.getFinalTransformation().cast<double>());
  return delta * guess;
}

Eigen::Isometry3d CloudMap::add(const std::vector<Eigen::Vector3f>& points_K, const std::vector<Color>& colors,
                                const Eigen::Isometry3d& odometry_T_W_K) {
  Eigen::Isometry3d T_W_K = correction_ * odometry_T_W_K;
  if (p_.icp && !cells_.empty()) {
    T_W_K = refine(points_K, T_W_K);
    correction_ = T_W_K * odometry_T_W_K.inverse();
  }
  ++frames_;
  const bool coloured = colors.size() == points_K.size();
  const double r2 = p_.max_range_m > 0 ? p_.max_range_m * p_.max_range_m : INFINITY;
  const Eigen::Isometry3f T = T_W_K.cast<float>();
  if (index_.empty()) index_.reserve(points_K.size() / 4);
  // Neighbouring pixels mostly fall into the same voxel: the previous point's cell is
  // reused without a lookup, and the voxels of the last rows are found in a small
  // direct-mapped cache that stays in L1 (a voxel of 2 cm spans several image rows) before
  // the index, whose probes miss the cache.
  constexpr int kRecentBits = 10;
  struct Recent {
    std::int64_t key = std::numeric_limits<std::int64_t>::min();
    std::uint32_t cell = 0;
  };
  std::array<Recent, std::size_t(1) << kRecentBits> recent{};
  std::int64_t last_key = -1;
  std::uint32_t last_cell = 0;
  for (std::size_t i = 0; i < points_K.size(); ++i) {
    const Eigen::Vector3f& p = points_K[i];
    if (!p.allFinite() || double(p.squaredNorm()) > r2) continue;
    const Eigen::Vector3f q = T * p;
    const std::int64_t k = voxel_key(q, inv_leaf_);
    if (k != last_key) {
      Recent& r = recent[std::size_t((std::uint64_t(k) * 0x9E3779B97F4A7C15ULL) >> (64 - kRecentBits))];
      if (r.key == k) {
        last_cell = r.cell;
      } else {
        bool fresh = false;
        last_cell = index_.find_or_insert(k, std::uint32_t(cells_.size()), fresh);
        if (fresh) cells_.emplace_back();
        r.key = k, r.cell = last_cell;
      }
      last_key = k;
    }
    Cell& c = cells_[last_cell];
    c.sum += q;
    ++c.count;
    if (coloured) c.color = colors[i];
    c.last_seen = frames_;
  }
  if (cells_.size() > p_.max_points) evict();
  return T_W_K;
}

void CloudMap::evict() {
  // Keep the 90% most recently seen voxels of the bound (one pass, then rebuild the index).
  const std::size_t keep = std::max<std::size_t>(1, p_.max_points * 9 / 10);
  std::vector<std::int64_t> seen(cells_.size());
  for (std::size_t i = 0; i < cells_.size(); ++i) seen[i] = cells_[i].last_seen;
  std::nth_element(seen.begin(), seen.begin() + std::ptrdiff_t(cells_.size() - keep), seen.end());
  const std::int64_t cutoff = seen[cells_.size() - keep];
  std::vector<Cell> kept;
  kept.reserve(keep);
  // Older than the cutoff go; at the cutoff, as many as fit (in storage order: deterministic).
  std::size_t newer = 0;
  for (const Cell& c : cells_) newer += c.last_seen > cutoff;
  std::size_t at_cutoff = keep - newer;
  for (const Cell& c : cells_) {
    if (c.last_seen > cutoff) {
      kept.push_back(c);
    } else if (c.last_seen == cutoff && at_cutoff > 0) {
      kept.push_back(c);
      --at_cutoff;
    }
  }
  evicted_ += cells_.size() - kept.size();
  cells_.swap(kept);
  index_.clear();
  index_.reserve(cells_.size());
  bool fresh = false;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    index_.find_or_insert(key(cells_[i].sum / float(cells_[i].count)), std::uint32_t(i), fresh);
}

void CloudMap::export_points(const Eigen::Isometry3d& T_X_W, std::vector<Eigen::Vector3f>& points,
                             std::vector<Color>& colors) const {
  points.resize(cells_.size());
  colors.resize(cells_.size());
  const Eigen::Isometry3f T = T_X_W.cast<float>();
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    points[i] = T * (cells_[i].sum / float(cells_[i].count));
    colors[i] = cells_[i].color;
  }
}

void CloudMapNode::setup(Spec& s) {
  s.describe(
      "The map Omega (paper A §III-B): clouds of successive frames concatenated with the robot's poses (odometry or "
      "dataset, from the frame's T_W_R), one point per voxel, optionally refined by ICP; emitted in the current "
      "camera frame K (or R) for the tracers and the person's view.");
  s.input<PointCloud>("cloud", "the frame's cloud (camera body frame K)");
  s.optional_input<RgbdFrame>("frame", "the frame whose T_W_R (has_world_pose) places the cloud; absent: a static robot");
  s.output<PointCloud>("map", "Omega in the current camera frame K (or R, see output_frame)");
  // The map's parameters, bound in place (their defaults are CloudMapParams').
  CloudMapParams& o = p_;
  const CloudMapParams d;
  s.param(o.leaf_m, "leaf_m", "one point per voxel of this size (m)", d.leaf_m).range(0.001, 1.0);
  s.param(max_points_, "max_points", "memory bound: beyond it the least recently seen voxels are dropped",
          int(d.max_points))   // (an int here: the parameters hold a size_t)
      .range(1000, 100000000);
  s.param(o.max_range_m, "max_range_m", "points farther from the camera are not added (0: all)", d.max_range_m)
      .range(0, 100);
  s.param(o.icp, "icp", "refine each pose by ICP against the map (PCL)", d.icp);
  s.param(o.icp_max_distance_m, "icp_max_distance_m", "ICP correspondence distance (m)", d.icp_max_distance_m)
      .range(0.001, 2.0);
  s.param(o.icp_iterations, "icp_iterations", "ICP iterations", d.icp_iterations).range(1, 500);
  s.param(o.icp_leaf_m, "icp_leaf_m", "clouds are thinned to this voxel size for ICP (m)", d.icp_leaf_m)
      .range(0.002, 1.0);
  s.param(o.icp_range_m, "icp_range_m", "only points nearer than this to the camera take part in ICP (0: all)",
          d.icp_range_m)
      .range(0.0, 100.0);
  // The node's own (their defaults are these declarations).
  s.param(output_frame_, "output_frame", "frame of the emitted map", "K").choices({"K", "R"});
  s.param(colors_, "colors", "carry the points' colours", true);
}

CloudMapParams CloudMapNode::options() const {
  CloudMapParams p = p_;
  p.max_points = std::size_t(max_points_);
  return p;
}

void CloudMapNode::open(Context&) { map_ = std::make_unique<CloudMap>(options()); }

void CloudMapNode::process(Context& c) {
  auto cloud = c.get<PointCloud>("cloud");
  if (cloud->frame != "K")
    throw InvalidInput(c.node_name() + ": expected a cloud in the camera body frame K, got frame '" + cloud->frame + "'");
  auto frame = c.get_if<RgbdFrame>("frame");
  const Eigen::Isometry3d T_W_R = frame && frame->has_world_pose ? frame->T_W_R : Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d T_W_K = map_->add(cloud->points, colors_ ? cloud->colors : std::vector<CloudMap::Color>{},
                                            T_W_R * cloud->T_R_K);
  PointCloud out;
  out.index = cloud->index;
  out.frame = output_frame_;
  out.T_R_K = cloud->T_R_K;
  const Eigen::Isometry3d T_K_W = T_W_K.inverse();
  map_->export_points(output_frame_ == "K" ? T_K_W : cloud->T_R_K * T_K_W, out.points, out.colors);
  if (!colors_) out.colors.clear();
  out.width = int(out.points.size());
  out.height = 1;
  c.emit("map", std::move(out));
}

}  // namespace perspecta::mapping
