// Reading the release's binary trees, and reading / writing the project's forest files.
//
// Release tree (`treeNNN.bin`, ../shared/data/README.md): little-endian int32/float32.
//   header: max_depth, n_leaves, patch_w, patch_h, n_channels (must be 1, depth)
//   2^(max_depth+1)-1 nodes, breadth-first (children of i: 2i+1, 2i+2), each
//     2 ignored int32 + [leaf, x1, y1, x2, y2, w1, h1, w2, h2, channel, threshold]
//     (leaf = -1 for a split; unreachable nodes below leaves are ignored)
//   n_leaves leaves, each: 1 ignored int32, p_head, 6 means (x, y, z mm; pitch, yaw, roll deg), trace
//
// Project forest (`*.forest`, version 1), little-endian:
//   char[8]  magic "PSPFRST\0"
//   u32      version (1)
//   u32      patch_width, patch_height, n_trees
//   u32      description length, then that many bytes (UTF-8 text, e.g. the training config)
//   per tree: u32 max_depth, u32 n_nodes, u32 n_leaves,
//             n_nodes x {i16 x1, y1, w1, h1, x2, y2, w2, h2; f32 threshold; i32 left; i32 leaf}
//             n_leaves x {f32 p_head; f32 offset x, y, z (mm, optical); f32 pitch, yaw, roll (deg); f32 trace}
//   u64      FNV-1a 64 of every byte before it
// Version 2 (written since 2026-12-22) adds, after the description,
//   u32      flags: bit 0 = calibration present, bit 1 = the leaves' angle spreads are measured
//   f32      pitch offset, pitch gain, yaw offset, yaw gain (AngleCalibration; 0, 1, 0, 1 when absent)
//   f32      angle weight floor, maximum angle spread, angle mode radius (deg, AngleEstimation:
//            the estimation the calibration was fitted with; 0 = the release's mean)
// and to every leaf, after the trace, f32 angle standard deviations (pitch, yaw, roll, deg;
// zero unless bit 1).
// Version 1 files are still read (no angle spreads, no calibration).
// Truncated, corrupt or inconsistent files throw perspecta::InvalidInput naming the file.
#pragma once

#include <filesystem>

#include "perspecta/head_pose/forest.hpp"

namespace perspecta::head_pose {

inline constexpr char kForestMagic[8] = {'P', 'S', 'P', 'F', 'R', 'S', 'T', '\0'};
inline constexpr std::uint32_t kForestVersion = 2;   // written; versions 1 and 2 are read

// One tree of the DAGM 2011 release.
Tree read_release_tree(const std::filesystem::path& file, int* patch_width = nullptr, int* patch_height = nullptr);

// Every `tree%03d.bin` of a folder, in order from tree000 (or from the folder's `trees/`);
// `max_trees` > 0 keeps only the first ones.
Forest read_release_forest(const std::filesystem::path& folder, int max_trees = 0);

// The project's own format.
Forest read_forest(const std::filesystem::path& file);
// `version` 1 writes the old format (without angle spreads; refuses a calibration).
void write_forest(const Forest& forest, const std::filesystem::path& file, std::uint32_t version = kForestVersion);

// A file in the project's format, a single release tree file, or a folder of release trees.
Forest load_forest(const std::filesystem::path& path, int max_trees = 0);

}  // namespace perspecta::head_pose
