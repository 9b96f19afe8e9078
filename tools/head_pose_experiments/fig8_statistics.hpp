// Fig. 8 (paper A): is the horizontal error of spatial perspective taking lower with
// normalised views? Frames of one subject looking at one focal point are repeated
// measurements, so the test runs over units (subject x focal point) and subjects, through
// the core/ab statistics.
#pragma once

#include <cmath>
#include <vector>

#include "perspecta/ab/bootstrap.hpp"
#include "perspecta/ab/paired_t_test.hpp"
#include "perspecta/ab/permutation_test.hpp"
#include "perspecta/ab/wilcoxon.hpp"

namespace perspecta::head_pose {

// Per (method, frame) record of the scene experiment.
struct Record {
  int subject = 0, focal = 0;
  double true_yaw = NAN, est_yaw = NAN;   // degrees, in R (yaw of the head frame; 180 = facing the robot)
  bool detected = false;
  double yaw_err = NAN, pitch_err = NAN, position_mm = NAN, horizontal_err = NAN;
};

struct Fig8Test {
  int frames = 0;     // frame pairs where both methods detected the head
  int units = 0;      // subject x focal point with at least one such frame: n of the tests
  int subjects = 0;
  ab::WilcoxonResult wilcoxon;        // over units (exact for n <= 25 without ties)
  ab::TTestResult t_test;             // over units
  ab::PermutationResult permutation;  // signs flipped per subject
  ab::BootstrapResult ci;             // mean difference (a - b, degrees) and d_z over subjects
};

// a and b: the same frames (same order) under two methods; difference = a - b of the
// horizontal error.
Fig8Test fig8_test(const std::vector<Record>& a, const std::vector<Record>& b);

}  // namespace perspecta::head_pose
