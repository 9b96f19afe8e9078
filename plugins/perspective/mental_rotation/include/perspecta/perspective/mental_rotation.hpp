// perspective.mental_rotation: level-2 visual perspective taking (paper A §V-A, Eq. 9-12).
// The cloud (a frame, or the map Omega) is transformed into a person's head frame H_j and
// rendered through a pinhole at the nose tip looking along the gaze: an approximation of
// what the person sees.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "perspecta/geometry.hpp"
#include "perspecta/image.hpp"
#include "perspecta/messages/head_poses.hpp"
#include "perspecta/messages/image_message.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/node.hpp"

namespace perspecta::perspective {

// Eq. 9-11: the head pose h_j^K = (x, y, z, yaw, pitch, roll) as T_K_H.
inline Eigen::Isometry3d head_transform(const Eigen::Vector3d& position_K, double yaw, double pitch, double roll) {
  return pose_from_ypr(position_K, yaw, pitch, roll);
}

// Eq. 12: Omega^H = T_H_K Omega^K. Deviation: the paper applies T_{K->H} built from the
// head pose in K (Eq. 11) directly; that matrix maps head coordinates into K, so points of
// K reach the head frame through its inverse, T_H_K = T_K_H^-1, used here. Non-finite
// points are kept as NaN (organised clouds keep their layout).
void to_head_frame(const std::vector<Eigen::Vector3f>& in, const Eigen::Isometry3d& T_H_cloud,
                   std::vector<Eigen::Vector3f>& out);

struct ViewOptions {
  int width = 640, height = 480;
  double horizontal_fov_deg = 90.0;   // of the rendered pinhole
  double min_depth_m = 0.1;           // nearer points (the person's own nose and cheeks) are skipped
  double max_depth_m = 12.0;
  double point_spacing_m = 0.01;      // expected spacing of the cloud's points: sets the splat size
  int max_splat_px = 8;
  bool fill_holes = true;             // one pass filling pixels enclosed by nearer neighbours
  std::array<std::uint8_t, 3> background{40, 40, 40};   // BGR
};

struct RenderedView {
  ColorImage image;   // BGR
  DepthImage depth;   // metres along the gaze, 0 = nothing
  Intrinsics intrinsics;
  std::size_t points_drawn = 0;
};

// Renders points given in a head frame H (x gaze, y left, z up) through a pinhole at the
// origin looking along x: z-buffered square splats whose size follows the depth. `colors`
// (BGR) may be empty: the depth is then colour-coded.
RenderedView render_view(const std::vector<Eigen::Vector3f>& points_H,
                         const std::vector<std::array<std::uint8_t, 3>>& colors, const ViewOptions& options);
// The same view of points given in another frame, each taken into H by T_H_cloud as
// to_head_frame takes it (Eq. 12) while it is drawn: the result of
// render_view(to_head_frame(points, T_H_cloud), colors, options) without the head-frame copy.
RenderedView render_view(const std::vector<Eigen::Vector3f>& points, const Eigen::Isometry3d& T_H_cloud,
                         const std::vector<std::array<std::uint8_t, 3>>& colors, const ViewOptions& options);

class MentalRotationNode : public Node {
 public:
  void setup(Spec& s) override;
  void open(Context& c) override;
  void process(Context& c) override;

  // What the views are rendered with: the parameters, bound in place (their defaults are
  // ViewOptions'), the background colour from `background`.
  ViewOptions options() const;

 private:
  // The parameters, bound in setup: the view's (their defaults are ViewOptions') and the
  // node's own (their defaults are the declarations).
  ViewOptions opt_;
  std::vector<double> background_;
  int person_id_{};
  bool render_{};
};

}  // namespace perspecta::perspective
