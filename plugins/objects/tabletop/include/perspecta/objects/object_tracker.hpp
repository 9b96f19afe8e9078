// Stable object ids across frames. A detection continues the track it is nearest to among
// those seen in the previous frame (within `gate_m`); otherwise it takes up a lost track of
// the same label (nearest, within `reentry_m`): an object that left the view, or was hidden,
// and re-entered keeps its id. Each track's label is the vote of all its detections
// (weighted by the classifier's confidence), so one misclassified frame does not rename it.
//
// Object permanence (paper A §III-B: the robot keeps its map of the scene): a track not
// detected in this frame, seen within `remember_frames`, whose last position the caller
// finds hidden from the camera (something in front of it), is reported by remembered() at
// that position, so an object occluded for a while keeps its place and id in P. A track
// whose last position is in plain view but empty has left and is not reported.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace perspecta::objects {

struct TrackerOptions {
  double gate_m = 0.1;      // largest motion between consecutive frames
  double reentry_m = 1.5;   // largest distance at which a lost track of the same label is taken up
  int remember_frames = 30; // frames a hidden object is reported at its last position (0: never)
};

struct Detection {
  Eigen::Vector3d position_R = Eigen::Vector3d::Zero();
  std::string label;
  double confidence = 1.0;
  double radius = 0;
};

// A track reported without a detection in this frame (remembered()).
struct RememberedObject {
  int id = 0;
  std::string label;
  Eigen::Vector3d position_R = Eigen::Vector3d::Zero();
  double radius = 0;
  int frames_unseen = 0;   // frames since it was last detected (>= 1)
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
  // After update(): the tracks not detected in that frame, last detected at most
  // remember_frames ago, whose last position `hidden(position_R, radius)` finds hidden.
  std::vector<RememberedObject> remembered(const std::function<bool(const Eigen::Vector3d&, double)>& hidden) const;
  std::size_t tracks() const { return tracks_.size(); }
  void reset() { *this = ObjectTracker(o_); }

 private:
  struct Track {
    int id = 0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double radius = 0;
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
