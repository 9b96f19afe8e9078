// eval.perception: the whole markerless chain scored against a synthetic scene's truth.
// Estimated heads are paired with true heads by nose tip, estimated objects with true objects
// by centre; the truth of S and L is the scene's exact visibility and side of the TRUE object
// from the TRUE head, so an error of any stage (head pose, object position or label, tracer,
// judge) counts. True pairs without an estimate (missed head or object) and estimated pairs
// without a true counterpart (spurious head or object) count as wrong.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/metrics.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/perception.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/roles/evaluator.hpp"

namespace perspecta::eval {

struct PerceptionMatching {
  double head_radius_m = 0.25;     // nose tips farther apart than this are different people
  double object_radius_m = 0.08;   // object centres farther apart than this are different objects
  double person_radius_m = 0.35;   // a spurious object this close (horizontally, in R) to a true head is a person part
};

// Counts of one frame (or summed over frames).
struct PerceptionScore {
  std::int64_t frames = 0;
  std::int64_t true_heads = 0, found_heads = 0, spurious_heads = 0;
  double angle_error_sum_deg = 0, yaw_error_sum_deg = 0;   // over found heads
  std::int64_t true_objects = 0, found_objects = 0, spurious_objects = 0, right_labels = 0;
  std::int64_t person_parts = 0;               // spurious objects at a person
  std::int64_t frames_with_person_part = 0;
  // Frames whose P had no head / no object (an empty row or column: why P is empty).
  std::int64_t frames_without_heads = 0, frames_without_objects = 0;
  // Entries: every true (head, object) pair plus every estimated pair without a true one.
  std::int64_t entries = 0, s_right = 0, l_right = 0, p_right = 0;
  // True entries whose true side is central (what a person looks at), and those judged central.
  std::int64_t central_true = 0, central_right = 0;

  PerceptionScore& operator+=(const PerceptionScore& o);
  double head_detection() const;     // found / true heads
  double mean_angle_error_deg() const;
  double mean_yaw_error_deg() const;
  double object_recall() const;      // found / true objects
  double object_precision() const;   // found / estimated objects
  double label_accuracy() const;     // right labels / found objects
  double s_accuracy() const;         // over all entries
  double l_accuracy() const;
  double p_accuracy() const;         // S and L both right
  double person_part_frame_rate() const;
  double central_recall() const;     // central_right / central_true
};

// Scores one frame: P was assembled from `heads` and `objects` (ids link them).
PerceptionScore score_perception(const PerceptionMatrix& P, const HeadPoses& heads, const Objects& objects,
                                 const SceneTruth& truth, const PerceptionMatching& matching = {});

class PerceptionEvaluator : public Evaluator {
 public:
  PerceptionEvaluator() : Evaluator("per-frame figures of every stage; at the end the whole run's (final)") {}
  void open(Context& c) override;
  const PerceptionScore& totals() const { return totals_; }
  // What heads, objects and people are matched with: the parameters, bound in place (their
  // defaults are PerceptionMatching's).
  const PerceptionMatching& options() const { return m_; }

 protected:
  void configure(Spec& s) override;
  std::optional<Metrics> evaluate(Context& c) override;
  std::optional<Metrics> final_metrics(Context& c) override;

 private:
  PerceptionMatching m_;
  PerceptionScore totals_;
};

// The figures of a score as "name value" metrics (the names eval.perception emits).
Metrics to_metrics(const PerceptionScore& s, std::int64_t index);
// One line summing a score up (the evaluator's log at the end).
std::string summary(const PerceptionScore& s);

}  // namespace perspecta::eval
