// Stable object ids across frames. A detection continues the track it is nearest to among
// those seen in the previous frame (within `gate_m`); otherwise it takes up a lost track of
// the same label (nearest, within `reentry_m`): an object that left the view, or was hidden,
// and re-entered keeps its id. Each track's label is the vote of all its detections
// (weighted by the classifier's confidence), so one misclassified frame does not rename it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace perspecta::objects {

struct TrackerOptions {
  double gate_m = 0.1;      // largest motion between consecutive frames
  double reentry_m = 1.5;   // largest distance at which a lost track of the same label is taken up
};

struct Detection {
  Eigen::Vector3d position_R = Eigen::Vector3d::Zero();
  std::string label;
  double confidence = 1.0;
};

struct TrackedObject {
  int id = 0;
  std::string label;        // the track's voted label
  double label_share = 1;   // share of the track's votes for it
};

class ObjectTracker {
 public:
  explicit ObjectTracker(TrackerOptions o = {}) : o_(o) {}
  // Assigns one id and voted label per detection of this frame (frames in order).
  std::vector<TrackedObject> update(const std::vector<Detection>& detections);
  std::size_t tracks() const { return tracks_.size(); }
  void reset() { *this = ObjectTracker(o_); }

 private:
  struct Track {
    int id = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    std::map<std::string, double> votes;
    std::int64_t last_seen = -1;
    std::string voted() const;
  };
  TrackerOptions o_;
  std::vector<Track> tracks_;
  std::int64_t frame_ = 0;
  int next_id_ = 0;
};

}  // namespace perspecta::objects
