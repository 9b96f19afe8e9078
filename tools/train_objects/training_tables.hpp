// Random table scenes for learning and testing objects.tabletop's classifier: the table of
// the paper's set-up with 4-8 objects of the known classes (those of the paper's and the
// demo's scenes, configs/scenes/) at random places and orientations, 0-1 occluding boards or
// boxes (class "occluder": on the table, not objects), and sometimes a person at the far
// end. Seeded: one seed, one scene.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/scene_truth.hpp"

namespace perspecta::objects {

// The label the occluders' clusters learn (objects.tabletop drops it by default).
inline constexpr const char* kOccluderLabel = "occluder";

// The known object classes (one entry per appearance; a class may have several).
const std::vector<std::string>& known_object_lines();
std::vector<std::string> known_object_classes();

// A random table scene as YAML (frames: `frames`).
std::string random_table_scene(std::uint64_t seed, int frames);

struct LabelledFrame {
  std::shared_ptr<const PointCloud> cloud;
  std::shared_ptr<const SceneTruth> truth;
  std::vector<Object> occluders;   // the occluders' centres in R, labelled kOccluderLabel
};

// Renders a scene (with depth noise) and returns each frame's cloud and truth.
std::vector<LabelledFrame> render_table_scene(const std::string& yaml, const std::string& name, int frames,
                                              std::uint64_t seed);

}  // namespace perspecta::objects
