// Pictures of one tick of a perspective-taking graph: the camera image with heads, gaze,
// objects, lines of sight and side labels drawn on it; the depth image colour-mapped;
// and a top-down plot of the scene in the robot frame R. Plain functions over SDK
// messages (OpenCV stays in the .cpp files).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/image.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/png_writer.hpp"   // write_png, for the pictures drawn here

namespace perspecta::sinks {

// What is drawn; any pointer may be null.
struct SceneInputs {
  const RgbdFrame* frame = nullptr;
  const HeadPoses* heads = nullptr;
  const Objects* objects = nullptr;
  const VisibilityMatrix* visibility = nullptr;
  const SideMatrix* sides = nullptr;
  const PointCloud* cloud = nullptr;
  const SceneTruth* truth = nullptr;
};

struct DrawingOptions {
  double gaze_length_m = 0.5;            // length of the gaze arrows
  double head_radius_m = 0.09;           // drawn head size
  std::vector<double> depth_range_m;     // [min, max] of the depth colour map; empty = 2nd..98th percentile
  std::vector<double> topdown_extent_m;  // [x_min, x_max, y_min, y_max] in R; empty = fitted to the content
  int topdown_size_px = 800;             // side of the top-down plot area
  int min_width_px = 640;                // small camera images are enlarged (nearest) to at least this width
  int cloud_points_max = 40000;          // cloud points drawn in the top-down plot (even subsampling)
};

// The camera image (or, without colour, the depth as grey) with the overlays, enlarged
// to at least min_width_px. Empty when there is no frame.
ColorImage draw_overlay(const SceneInputs& in, const DrawingOptions& opt);
// Depth colour-mapped (turbo; black = no depth) with a colour bar in metres.
ColorImage draw_depth(const RgbdFrame& frame, const DrawingOptions& opt);
// Top-down plot in R: x forward is up, y left is left. Empty when there is nothing to draw.
ColorImage draw_topdown(const SceneInputs& in, const DrawingOptions& opt);

// A file-name-safe version of a name ("view of H1" -> "view_of_H1"); "image" if empty.
std::string safe_file_name(const std::string& name);

// The pixel-to-picture mapping of draw_overlay: enlargement factor for an image width.
int overlay_scale(int image_width, int min_width_px);

}  // namespace perspecta::sinks
