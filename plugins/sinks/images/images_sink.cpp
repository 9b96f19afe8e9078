#include "perspecta/sinks/images_sink.hpp"

#include <algorithm>
#include <cstdio>

#include "perspecta/errors.hpp"

namespace perspecta::sinks {
namespace fs = std::filesystem;

void ImagesSink::setup(Spec& s) {
  s.describe(
      "Writes PNG pictures per tick into its folder: overlay_<tick>.png (camera image with heads, gaze arrows, "
      "objects, lines of sight green = visible / red = occluded, side labels, ground truth in white), "
      "depth_<tick>.png (colour-mapped depth with a scale in metres), topdown_<tick>.png (the scene from above "
      "in the robot frame: camera, heads with gaze, objects, lines of sight, cloud), and every image / image set "
      "as <name>_<tick>.png.");
  s.optional_input<RgbdFrame>("frame", "camera frame: background of the overlay, the depth picture");
  s.optional_input<HeadPoses>("heads", "estimated heads (camera body frame K)");
  s.optional_input<Objects>("objects", "objects (robot frame R)");
  s.optional_input<VisibilityMatrix>("visibility", "lines of sight (frame K)");
  s.optional_input<SideMatrix>("sides", "left / central / right of each object for each head");
  s.optional_input<PointCloud>("cloud", "scene points for the top-down plot");
  s.optional_input<SceneTruth>("truth", "ground truth, drawn in white (overlay) / dark outlines (top-down)");
  s.optional_input<ImageMessage>("image", "an image written as it is");
  s.optional_input<ImageSet>("images", "images written as they are");
  declare_output_folder(s);
  s.param(write_, "write", "pictures to write: overlay, depth, topdown, images",
          std::vector<std::string>{"overlay", "depth", "topdown", "images"})
      .choices({"overlay", "depth", "topdown", "images"});
  // Bound in place (their defaults are DrawingOptions').
  DrawingOptions& o = opt_;
  const DrawingOptions d;
  s.param(o.gaze_length_m, "gaze_length_m", "length of the drawn gaze arrows (m)", d.gaze_length_m).range(0.01, 10);
  s.param(o.head_radius_m, "head_radius_m", "drawn head radius (m)", d.head_radius_m).range(0.01, 1);
  s.param(o.depth_range_m, "depth_range_m", "[min, max] of the depth colour scale (m); empty = automatic",
          d.depth_range_m)
      .range(0, 100);
  s.param(o.topdown_extent_m, "topdown_extent_m",
          "[x_min, x_max, y_min, y_max] of the top-down plot in R (m); empty = fitted to the content",
          d.topdown_extent_m)
      .range(-1000, 1000);
  s.param(o.topdown_size_px, "topdown_size_px", "side of the top-down plot (pixels)", d.topdown_size_px)
      .range(200, 4000);
  s.param(o.min_width_px, "min_width_px", "smaller camera images are enlarged to at least this width", d.min_width_px)
      .range(1, 8000);
  s.param(o.cloud_points_max, "cloud_points_max", "cloud points drawn in the top-down plot", d.cloud_points_max)
      .range(0, 10000000);
}

void ImagesSink::open(Context& c) {
  if (!opt_.depth_range_m.empty() &&
      (opt_.depth_range_m.size() != 2 || !(opt_.depth_range_m[1] > opt_.depth_range_m[0])))
    throw InvalidInput(c.node_name() + ": depth_range_m: expected [min, max] with max > min or []");
  if (!opt_.topdown_extent_m.empty() &&
      (opt_.topdown_extent_m.size() != 4 || !(opt_.topdown_extent_m[1] > opt_.topdown_extent_m[0]) ||
       !(opt_.topdown_extent_m[3] > opt_.topdown_extent_m[2])))
    throw InvalidInput(c.node_name() + ": topdown_extent_m: expected [x_min, x_max, y_min, y_max] or []");
  folder_ = output_folder(c);
}

void ImagesSink::process(Context& c) {
  auto frame = c.get_if<RgbdFrame>("frame");
  auto heads = c.get_if<HeadPoses>("heads");
  auto objects = c.get_if<Objects>("objects");
  auto visibility = c.get_if<VisibilityMatrix>("visibility");
  auto sides = c.get_if<SideMatrix>("sides");
  auto cloud = c.get_if<PointCloud>("cloud");
  auto truth = c.get_if<SceneTruth>("truth");
  const SceneInputs in{frame.get(), heads.get(), objects.get(), visibility.get(),
                       sides.get(), cloud.get(), truth.get()};
  auto wants = [&](const char* w) { return std::find(write_.begin(), write_.end(), w) != write_.end(); };
  char tick[32];
  std::snprintf(tick, sizeof(tick), "_%06lld.png", static_cast<long long>(c.tick()));

  if (wants("overlay") && frame) {
    const ColorImage im = draw_overlay(in, opt_);
    if (!im.empty()) write_png(folder_ / (std::string("overlay") + tick), im);
  }
  if (wants("depth") && frame && !frame->depth.empty())
    write_png(folder_ / (std::string("depth") + tick), draw_depth(*frame, opt_));
  if (wants("topdown")) {
    const ColorImage im = draw_topdown(in, opt_);
    if (!im.empty()) write_png(folder_ / (std::string("topdown") + tick), im);
  }
  if (wants("images")) {
    if (auto im = c.get_if<ImageMessage>("image"); im && !im->image.empty())
      write_png(folder_ / (safe_file_name(im->name) + tick), im->image);
    if (auto set = c.get_if<ImageSet>("images"))
      for (std::size_t k = 0; k < set->images.size(); ++k) {
        if (set->images[k].empty()) continue;
        const std::string name =
            k < set->names.size() && !set->names[k].empty() ? set->names[k] : "image" + std::to_string(k);
        write_png(folder_ / (safe_file_name(name) + tick), set->images[k]);
      }
  }
}

}  // namespace perspecta::sinks
