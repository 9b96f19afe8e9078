// Why objects.tabletop misses objects (perspecta-train-objects --diagnose): generated scenes
// are rendered with the renderer's label buffer, so every point of the cloud knows which
// true object, occluder, person or table it came from; segment_tabletop's trace says what
// became of it. Each true object the evaluation would count as missed (no emitted object
// within 8 cm, one to one, nearest first, as eval.perception pairs them) gets one reason.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "perspecta/objects/object_classifier.hpp"
#include "perspecta/objects/tabletop.hpp"

namespace perspecta::objects {

struct MissDiagnosis {
  int frames = 0;
  int true_objects = 0, found = 0, right_labels = 0;
  int remembered = 0, found_remembered = 0;   // objects reported from memory; of them paired with a true object
  int never_observed = 0;            // objects without a camera pixel in every frame of their scene so far
  int id_changes = 0;                // a found object whose tracked id differs from its previous frame's
  std::map<std::string, int> misses; // reason -> count (sums to true_objects - found)
  std::map<std::string, int> spurious; // emitted objects paired with no true object: what they are -> count
};

struct DiagnoseOptions {
  std::uint64_t first_seed = 1;
  int scenes = 50;
  int frames = 2;
  double match_m = 0.08;          // eval.perception's object_radius_m
  int merged_min_points = 20;     // another object / occluder / person contributes at least this many points
};

// Renders people_around_table scenes first_seed .. first_seed + scenes - 1 (depth noise on,
// true heads given to the person filter) and classifies every miss. `model`: the classifier
// and the detector's options (objects.tabletop's defaults: DetectorOptions{}).
MissDiagnosis diagnose_misses(const std::shared_ptr<const ObjectClassifier>& model, const DetectorOptions& options,
                             const DiagnoseOptions& d);

}  // namespace perspecta::objects
