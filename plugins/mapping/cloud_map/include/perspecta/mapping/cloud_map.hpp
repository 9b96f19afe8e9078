// mapping.cloud_map: the map Omega of paper A §III-B. The clouds of successive frames are
// concatenated in the world frame using the robot's odometry (or a dataset's poses),
// duplicates are removed per voxel, and the map is handed on in the current camera frame
// K (Omega^K), so the person's view (§V-A) shows what the robot saw before.
// Deviation: the paper uses RTAB-Map (appearance-based loop closure); here the poses are
// given, optionally refined by generalized ICP (PCL) against the map.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/rgbd_frame.hpp"
#include "perspecta/node.hpp"

namespace perspecta::mapping {

struct CloudMapParams {
  double leaf_m = 0.01;            // one point per voxel of this size (duplicates removed)
  std::size_t max_points = 2000000;   // bound: the least recently seen voxels are dropped beyond it
  double max_range_m = 0.0;        // points farther from the camera are not added (0: all)
  bool icp = false;                // refine each pose against the map (generalized ICP, PCL)
  double icp_max_distance_m = 0.05;
  int icp_iterations = 30;
  double icp_leaf_m = 0.03;        // both clouds are thinned to this voxel size for ICP
  double icp_range_m = 0.0;        // only nearer points take part (0: all)
};

class CloudMap {
 public:
  using Color = std::array<std::uint8_t, 3>;

  explicit CloudMap(CloudMapParams p = {});
  ~CloudMap();

  // Adds the points of a cloud (camera body frame K) seen from the camera pose T_W_K
  // (odometry). With ICP the pose is refined against the map first (a correction kept
  // for the following frames); the pose used is returned. Non-finite points are skipped.
  Eigen::Isometry3d add(const std::vector<Eigen::Vector3f>& points_K, const std::vector<Color>& colors,
                        const Eigen::Isometry3d& T_W_K);

  // The map's points mapped by T_X_W (e.g. T_K_W for Omega^K), with their colours.
  void export_points(const Eigen::Isometry3d& T_X_W, std::vector<Eigen::Vector3f>& points,
                     std::vector<Color>& colors) const;

  std::size_t size() const { return cells_.size(); }
  std::int64_t frames() const { return frames_; }
  std::size_t evicted() const { return evicted_; }
  // ICP's correction of the odometry so far: T_W_K = correction * T_W_K(odometry).
  const Eigen::Isometry3d& correction() const { return correction_; }
  const CloudMapParams& params() const { return p_; }

 private:
  struct Cell {
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();   // running sum of the voxel's points (W)
    std::uint32_t count = 0;
    Color color{0, 0, 0};
    std::int64_t last_seen = 0;
  };
  std::int64_t key(const Eigen::Vector3f& p_W) const;
  void evict();
  Eigen::Isometry3d refine(const std::vector<Eigen::Vector3f>& points_K, const Eigen::Isometry3d& guess) const;

  CloudMapParams p_;
  double inv_leaf_;
  // Voxel key -> cell: open addressing with linear probing in a power-of-two table, a
  // multiplicative hash (one multiply and a shift instead of std::unordered_map's division and
  // bucket chains: the hash lookups were 60% of the map's time per frame).
  class VoxelIndex {
   public:
    // The cell of `key`, inserting `fresh` when the key is new (then `inserted` is true).
    std::uint32_t find_or_insert(std::int64_t key, std::uint32_t fresh, bool& inserted);
    void reserve(std::size_t n);
    void clear();
    bool empty() const { return size_ == 0; }

   private:
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
    std::size_t slot(std::int64_t key) const {
      return std::size_t((std::uint64_t(key) * 0x9E3779B97F4A7C15ULL) >> shift_);
    }
    void grow(std::size_t capacity);
    struct Slot {
      std::int64_t key = 0;
      std::uint32_t cell = kEmpty;   // kEmpty: a free slot
    };
    std::vector<Slot> slots_;   // key and cell side by side: one cache miss per probe
    std::size_t size_ = 0;
    int shift_ = 64;
  };
  VoxelIndex index_;
  std::vector<Cell> cells_;
  std::int64_t frames_ = 0;
  std::size_t evicted_ = 0;
  Eigen::Isometry3d correction_ = Eigen::Isometry3d::Identity();
};

class CloudMapNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;
  const CloudMap* map() const { return map_.get(); }
  // The parameters the map is made with at open: what the parameters bound.
  CloudMapParams options() const;

 private:
  // The parameters, bound in setup: the map's (their defaults are CloudMapParams') and the
  // node's own (their defaults are the declarations).
  CloudMapParams p_;
  int max_points_{};
  std::string output_frame_;
  bool colors_{};
  std::unique_ptr<CloudMap> map_;
};

}  // namespace perspecta::mapping
