// synthetic_render_scene: previews a scene without the runtime.
//
//   synthetic_render_scene SCENE.yaml [--frame K] [--noise] [--seed S] [--out DIR] [--margins]
//
// Writes DIR/<scene>_<K>_rgb.png and _depth.png (depth colour-mapped, black = no depth)
// and prints the frame's ground truth (head poses, objects, visibility, sides). With
// --margins it also prints how robust each visibility is: for a hidden object, how far
// before the object's surface the line of sight is blocked; for a visible one, the
// clearance: how many of 8 parallel lines of sight offset by 3 cm also reach it.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "perspecta/data.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/synthetic/scene_parser.hpp"
#include "perspecta/synthetic/world.hpp"

using namespace perspecta;
using namespace perspecta::synthetic;

namespace {

// OpenCV reports a failed write (a missing --out folder, no permission) only by its result.
void write_or_fail(const std::string& file, const cv::Mat& img) {
  if (!cv::imwrite(file, img)) throw InvalidInput(file + ": cannot write the picture (does the --out folder exist?)");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: " << argv[0] << " SCENE.yaml [--frame K] [--noise] [--seed S] [--out DIR]\n";
    return 2;
  }
  std::filesystem::path scene_file = argv[1], out = ".";
  long frame = 0;
  bool noise = false, margins = false;
  unsigned long long seed = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--frame" && i + 1 < argc) frame = std::atol(argv[++i]);
    else if (a == "--noise") noise = true;
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--margins") margins = true;
    else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  try {
    SceneLoadOptions o;
    o.makehuman_dir = data_path("makehuman");
    World world(load_scene(scene_file, o));
    const RenderedFrame r = world.render(frame, noise, seed);
    const std::string stem = (out / (world.scene().name + "_" + std::to_string(frame))).string();
    cv::Mat rgb(r.buffers.rgb.height, r.buffers.rgb.width, CV_8UC3, const_cast<std::uint8_t*>(r.buffers.rgb.data.data()));
    write_or_fail(stem + "_rgb.png", rgb);
    cv::Mat depth(r.buffers.depth.height, r.buffers.depth.width, CV_32FC1, const_cast<float*>(r.buffers.depth.data.data()));
    cv::Mat d8, colour;
    depth.convertTo(d8, CV_8UC1, 255.0 / 5.0);
    cv::applyColorMap(d8, colour, cv::COLORMAP_JET);
    colour.setTo(cv::Scalar(0, 0, 0), depth == 0);
    write_or_fail(stem + "_depth.png", colour);

    const FrameTruth t = world.truth(frame, seed);
    std::printf("scene %s frame %ld: %zu heads, %zu objects\n", world.scene().name.c_str(), frame, t.heads.size(),
                t.objects.size());
    for (std::size_t j = 0; j < t.heads.size(); ++j) {
      const auto& h = t.heads[j];
      const Eigen::Vector3d ypr = ypr_from_rotation(h.T_W_H.linear());
      std::printf("  head %d %s: nose W (%.3f %.3f %.3f) ypr_deg (%.1f %.1f %.1f)\n", h.id, h.name.c_str(),
                  h.T_W_H.translation().x(), h.T_W_H.translation().y(), h.T_W_H.translation().z(), rad2deg(ypr[0]),
                  rad2deg(ypr[1]), rad2deg(ypr[2]));
      for (std::size_t i = 0; i < t.objects.size(); ++i) {
        const auto& s = t.sight(j, i);
        static const char* side[] = {"left", "central", "right"};
        std::printf("    %-12s %-8s azimuth %+6.1f deg  %-7s %s", t.objects[i].label.c_str(),
                    s.visible ? "visible" : "hidden", rad2deg(t.azimuth[j * t.objects.size() + i]),
                    side[int(t.side(j, i))], s.blocker.c_str());
        if (margins) {
          int object_index = 0, person_index = 0;
          for (std::size_t k = 0; k < world.scene().objects.size(); ++k)
            if (world.scene().objects[k].id == t.objects[i].id) object_index = int(k);
          for (std::size_t k = 0; k < world.scene().people.size(); ++k)
            if (world.scene().people[k].id == h.id) person_index = int(k);
          if (!s.visible) {
            std::printf("  blocked %.3f m before the surface",
                        (s.to_W - s.end_W).norm() - t.objects[i].radius);
          } else {
            const Eigen::Vector3d d = (s.to_W - s.from_W).normalized();
            const Eigen::Vector3d e1 = d.unitOrthogonal(), e2 = d.cross(e1);
            int clear = 0;
            for (int a = 0; a < 8; ++a) {
              const Eigen::Vector3d off = 0.03 * (std::cos(a * kPi / 4) * e1 + std::sin(a * kPi / 4) * e2);
              clear += world.line_of_sight(frame, s.from_W + off, s.to_W + off, object_index, person_index).visible;
            }
            std::printf("  clearance %d/8", clear);
          }
        }
        std::printf("\n");
      }
    }
    std::printf("wrote %s_rgb.png and %s_depth.png\n", stem.c_str(), stem.c_str());
  } catch (const InvalidInput& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  return 0;
}
