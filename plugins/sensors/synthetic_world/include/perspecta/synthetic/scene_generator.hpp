// Seeded random table scenes, written as scene YAML (the format load_scene reads), for
// experiments that need many uncurated scenes: people around a table looking from object
// to object (head pose, attention), and cluttered tables whose lines of sight graze
// occluders (level-1 perspective taking).
#pragma once

#include <cstdint>
#include <string>

namespace perspecta::synthetic {

enum class SceneKind {
  // 1-3 people at random places around the table (far end and sides, inside the camera's
  // view), 4-10 objects of the known classes, 0-3 occluders, heads turning between
  // objects over the frames.
  people_around_table,
  // 1-2 people close to the table, 6-10 objects, 2-4 occluders: most placed so that a
  // line of sight passes within a few centimetres of an occluder's edge or top, the rest
  // standing a few centimetres from an object.
  cluttered_table,
};

// Parses "people" / "people_around_table" and "clutter" / "cluttered_table"; throws
// InvalidInput naming the value and the accepted ones.
SceneKind scene_kind_from_string(const std::string& kind);
const char* to_string(SceneKind kind);

struct SceneGeneratorOptions {
  SceneKind kind = SceneKind::people_around_table;
  int frames = 90;
  int min_people = 1, max_people = 3;
  int min_objects = 4, max_objects = 10;
  int min_occluders = 0, max_occluders = 3;
  // Distance of a head centre from the table's edge (metres). The lower bound keeps the
  // torso (0.42 x 0.24 m by default) outside the table.
  double min_table_gap_m = 0.27, max_table_gap_m = 0.5;
  // cluttered_table: share of occluders placed across a line of sight (the others stand
  // beside an object), and how far the edge or top passes from the line.
  double grazing_share = 0.7;
  double grazing_offset_m = 0.04;

  // The defaults of a kind (the values above are people_around_table's).
  static SceneGeneratorOptions defaults(SceneKind kind);
};

// The scene for `seed`: the same seed and options give the same text on every machine
// (its own random generator, no std:: distributions). Throws InvalidInput on options
// out of range (min > max, no objects, frames < 1).
std::string generate_table_scene(std::uint64_t seed, const SceneGeneratorOptions& options = {});

}  // namespace perspecta::synthetic
