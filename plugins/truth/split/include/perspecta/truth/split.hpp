// truth.heads / truth.objects / truth.skeleton: the parts of a synthetic source's
// SceneTruth as the messages estimators would produce, so that a graph can run on exact
// heads or objects (or perturbed ones) in place of an estimator.
#pragma once

#include <random>

#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/objects.hpp"
#include "perspecta/messages/scene_truth.hpp"
#include "perspecta/node.hpp"

namespace perspecta::truth {

// Adds Gaussian noise to each head's nose-tip position (std `position_m` per axis) and
// to its yaw, pitch and roll (std `angle_rad` each); the head centre moves with the nose.
void perturb_heads(HeadPoses& heads, double position_m, double angle_rad, std::mt19937_64& rng);

class TruthHeads : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  double noise_position_m_{}, noise_angle_deg_{};
  std::mt19937_64 rng_;
};

class TruthObjects : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

 private:
  // The parameters, bound in setup (their defaults are the declarations).
  double noise_position_m_{};
  std::vector<std::string> labels_;
  std::mt19937_64 rng_;
};

class TruthSkeleton : public Node {
 public:
  void setup(Spec& s) override;
  void process(Context& c) override;
};

}  // namespace perspecta::truth
