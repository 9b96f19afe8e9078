#include "perspecta/perspective/mental_rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace perspecta::perspective {

namespace {
// Eq. 12 for one point (every caller goes through this, so the fused render below gives the
// very points to_head_frame gives).
inline Eigen::Vector3f head_point(const Eigen::Matrix3f& R, const Eigen::Vector3f& t, const Eigen::Vector3f& p) {
  return Eigen::Vector3f(R * p + t);
}
}  // namespace

void to_head_frame(const std::vector<Eigen::Vector3f>& in, const Eigen::Isometry3d& T_H_cloud,
                   std::vector<Eigen::Vector3f>& out) {
  out.resize(in.size());
  const Eigen::Matrix3f R = T_H_cloud.linear().cast<float>();
  const Eigen::Vector3f t = T_H_cloud.translation().cast<float>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < in.size(); ++i)
    out[i] = in[i].allFinite() ? head_point(R, t, in[i]) : Eigen::Vector3f(nan, nan, nan);
}

namespace {
// A perceptual colour ramp (near: warm, far: cool) for clouds without colour.
std::array<std::uint8_t, 3> depth_colour(double d, double lo, double hi) {
  const double t = std::clamp((d - lo) / std::max(1e-6, hi - lo), 0.0, 1.0);
  const double r = std::clamp(1.5 - std::abs(4 * t - 1), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::abs(4 * t - 2), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::abs(4 * t - 3), 0.0, 1.0);
  return {std::uint8_t(255 * b), std::uint8_t(255 * g), std::uint8_t(255 * r)};
}

// The renderer of both render_view overloads; point_at(i) gives point i in the head frame (NaN:
// skipped). Per frame its cost is the splats and three passes over the image (the z-buffer's
// owners, the hole filling, the colours), so the passes work on rows and skip what the result
// does not need: the depth range only for clouds without colour, and the hole filling keeps
// copies of the two rows it reads before they change instead of copying the whole depth and
// owner images.
template <class PointAt>
RenderedView render_points(std::size_t n, const PointAt& point_at, const std::vector<std::array<std::uint8_t, 3>>& colors,
                           const ViewOptions& o) {
  if (o.width <= 0 || o.height <= 0 || !(o.horizontal_fov_deg > 0 && o.horizontal_fov_deg < 180))
    throw InvalidInput("perspective view: need a positive size and a field of view in (0, 180) degrees");
  RenderedView v;
  Intrinsics& K = v.intrinsics;
  K.width = o.width;
  K.height = o.height;
  K.fx = K.fy = (o.width / 2.0) / std::tan(deg2rad(o.horizontal_fov_deg) / 2);
  K.cx = (o.width - 1) / 2.0;
  K.cy = (o.height - 1) / 2.0;
  const int W = o.width, H = o.height;
  v.image = ColorImage(W, H);
  v.depth = DepthImage(W, H, 0.0f);
  const bool coloured = colors.size() == n && n > 0;
  std::vector<std::int32_t> owner(std::size_t(W) * H, -1);
  const double splat = 0.5 * K.fx * o.point_spacing_m;   // half-size (px) times depth
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f p = point_at(i);
    if (!p.allFinite()) continue;
    const double depth = p.x();   // along the gaze
    if (depth < o.min_depth_m || depth > o.max_depth_m) continue;
    // Body (x forward, y left, z up) -> optical (x right, y down, z forward).
    const double u = K.fx * (-p.y()) / depth + K.cx, w = K.fy * (-p.z()) / depth + K.cy;
    const int half = std::min(o.max_splat_px, int(std::ceil(splat / depth)));
    const int u0 = int(std::lround(u)), v0 = int(std::lround(w));
    if (u0 + half < 0 || v0 + half < 0 || u0 - half >= W || v0 - half >= H) continue;
    const int x0 = std::max(0, u0 - half), x1 = std::min(W - 1, u0 + half);
    const float z_new = float(depth);
    bool drawn = false;
    for (int y = std::max(0, v0 - half); y <= std::min(H - 1, v0 + half); ++y) {
      float* z = v.depth.row(y);
      std::int32_t* own = owner.data() + std::size_t(y) * W;
      for (int x = x0; x <= x1; ++x)
        if (z[x] == 0.0f || depth < z[x]) {
          z[x] = z_new;
          own[x] = std::int32_t(i);
          drawn = true;
        }
    }
    v.points_drawn += drawn;
  }
  // Depth range for the colour ramp (clouds without colour only).
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  if (!coloured)
    for (float z : v.depth.data)
      if (z > 0) lo = std::min(lo, double(z)), hi = std::max(hi, double(z));
  if (o.fill_holes && W > 2 && H > 2) {
    // A hole pixel with nearer content on both sides (horizontally or vertically) takes
    // the nearer neighbour: closes the gaps between splats of a sparse cloud. The test reads
    // the depth before this pass: rows above and the pixels to the left may have been filled,
    // so the previous and the current row are read from copies made before they changed (the
    // next row is untouched). A neighbour that passes the test is no hole, so its owner has
    // not changed either.
    std::vector<float> above(v.depth.row(0), v.depth.row(0) + W);
    std::vector<float> here(std::size_t(W), 0.0f);
    for (int y = 1; y + 1 < H; ++y) {
      float* row = v.depth.row(y);
      const float* below = v.depth.row(y + 1);
      std::copy(row, row + W, here.begin());
      std::int32_t* own = owner.data() + std::size_t(y) * W;
      for (int x = 1; x + 1 < W; ++x) {
        if (here[std::size_t(x)] != 0.0f) continue;
        const float pairs[2][2] = {{here[std::size_t(x - 1)], here[std::size_t(x + 1)]},
                                   {above[std::size_t(x)], below[x]}};
        const std::size_t from[2][2] = {{std::size_t(y) * W + std::size_t(x - 1), std::size_t(y) * W + std::size_t(x + 1)},
                                        {std::size_t(y - 1) * W + std::size_t(x), std::size_t(y + 1) * W + std::size_t(x)}};
        for (int k = 0; k < 2; ++k) {
          const float a = pairs[k][0], b = pairs[k][1];
          if (a > 0 && b > 0 && std::abs(a - b) < 0.1f * std::min(a, b)) {
            row[x] = std::min(a, b);
            own[x] = owner[a <= b ? from[k][0] : from[k][1]];
            break;
          }
        }
      }
      above.swap(here);
    }
  }
  std::uint8_t* px = v.image.data.data();
  for (int y = 0; y < H; ++y) {
    const std::int32_t* own = owner.data() + std::size_t(y) * W;
    const float* z = v.depth.row(y);
    for (int x = 0; x < W; ++x, px += 3) {
      const std::int32_t i = own[x];
      const std::array<std::uint8_t, 3> c =
          i < 0 ? o.background : coloured ? colors[std::size_t(i)] : depth_colour(z[x], lo, hi);
      px[0] = c[0], px[1] = c[1], px[2] = c[2];
    }
  }
  return v;
}
}  // namespace

RenderedView render_view(const std::vector<Eigen::Vector3f>& pts, const std::vector<std::array<std::uint8_t, 3>>& colors,
                         const ViewOptions& o) {
  return render_points(pts.size(), [&](std::size_t i) { return pts[i]; }, colors, o);
}

RenderedView render_view(const std::vector<Eigen::Vector3f>& points, const Eigen::Isometry3d& T_H_cloud,
                         const std::vector<std::array<std::uint8_t, 3>>& colors, const ViewOptions& o) {
  const Eigen::Matrix3f R = T_H_cloud.linear().cast<float>();
  const Eigen::Vector3f t = T_H_cloud.translation().cast<float>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  return render_points(
      points.size(),
      [&](std::size_t i) { return points[i].allFinite() ? head_point(R, t, points[i]) : Eigen::Vector3f(nan, nan, nan); },
      colors, o);
}

void MentalRotationNode::setup(Spec& s) {
  s.describe(
      "Level-2 visual perspective taking (paper A §V-A, Eq. 9-12): the cloud or map in each person's head frame, "
      "and the person's view rendered through a pinhole at the nose tip along the gaze.");
  s.input<PointCloud>("cloud", "the frame's cloud or the map (frame K or R)");
  s.input<HeadPoses>("heads", "the people");
  s.output<ImageSet>("views", "one rendered view per person, named person_<id>");
  s.output<PointCloud>("cloud_H", "the cloud in the head frame of the chosen person (frame \"H<id>\")");
  s.param(person_id_, "person_id", "whose head-frame cloud is emitted on cloud_H (-1: the first person)", -1)
      .range(-1, 1e6);
  s.param(render_, "render", "render the views (false: only cloud_H)", true);
  // Bound in place (their defaults are ViewOptions').
  ViewOptions& o = opt_;
  const ViewOptions d;
  s.param(o.width, "width", "view width (pixels)", d.width).range(16, 8192);
  s.param(o.height, "height", "view height (pixels)", d.height).range(16, 8192);
  s.param(o.horizontal_fov_deg, "horizontal_fov_deg", "horizontal field of view of the view (degrees)",
          d.horizontal_fov_deg)
      .range(1.0, 179.0);
  s.param(o.min_depth_m, "min_depth_m", "points nearer than this along the gaze are skipped (own face)", d.min_depth_m)
      .range(0.0, 10.0);
  s.param(o.max_depth_m, "max_depth_m", "points farther than this are skipped", d.max_depth_m).range(0.1, 1000.0);
  s.param(o.point_spacing_m, "point_spacing_m", "expected spacing of the cloud's points (sets the splat size)",
          d.point_spacing_m)
      .range(0.0, 1.0);
  s.param(o.max_splat_px, "max_splat_px", "largest splat half-size (pixels)", d.max_splat_px).range(0, 64);
  s.param(o.fill_holes, "fill_holes", "fill pixels enclosed by nearer neighbours", d.fill_holes);
  s.param(background_, "background", "background colour [B, G, R]",
          std::vector<double>{double(d.background[0]), double(d.background[1]), double(d.background[2])})
      .range(0, 255)
      .size(3);
}

ViewOptions MentalRotationNode::options() const {
  ViewOptions o = opt_;
  for (int k = 0; k < 3; ++k) o.background[std::size_t(k)] = std::uint8_t(std::lround(background_[std::size_t(k)]));
  return o;
}

void MentalRotationNode::open(Context&) { opt_ = options(); }

void MentalRotationNode::process(Context& c) {
  auto cloud = c.get<PointCloud>("cloud");
  auto heads = c.get<HeadPoses>("heads");
  Eigen::Isometry3d T_K_cloud;
  if (cloud->frame == "K") T_K_cloud = Eigen::Isometry3d::Identity();
  else if (cloud->frame == "R") T_K_cloud = cloud->T_R_K.inverse();
  else
    throw InvalidInput(c.node_name() + ": the cloud is in frame '" + cloud->frame + "'; expected 'K' or 'R'");
  ImageSet views;
  views.index = heads->index;
  bool emitted = false;
  for (const HeadPose& h : heads->heads) {
    if (!h.T_K_H.matrix().allFinite())
      throw InvalidInput(c.node_name() + ": head " + std::to_string(h.id) + " has a non-finite pose");
    const bool chosen = !emitted && (person_id_ < 0 || h.id == person_id_);
    if (!render_ && !chosen) continue;
    const Eigen::Isometry3d T_H_cloud = h.T_K_H.inverse() * T_K_cloud;   // Eq. 12
    if (chosen) {
      // The chosen person's cloud is transformed once, into the message, and rendered from it.
      PointCloud out;
      out.index = cloud->index;
      out.frame = "H" + std::to_string(h.id);
      out.width = cloud->width;
      out.height = cloud->height;
      to_head_frame(cloud->points, T_H_cloud, out.points);
      out.colors = cloud->colors;
      out.T_R_K = cloud->T_R_K;
      if (render_) {
        RenderedView v = render_view(out.points, cloud->colors, opt_);
        views.names.push_back("person_" + std::to_string(h.id));
        views.images.push_back(std::move(v.image));
      }
      c.emit("cloud_H", std::move(out));
      emitted = true;
    } else {
      // The others' views straight from the cloud, without a head-frame copy of it.
      RenderedView v = render_view(cloud->points, T_H_cloud, cloud->colors, opt_);
      views.names.push_back("person_" + std::to_string(h.id));
      views.images.push_back(std::move(v.image));
    }
  }
  if (render_) c.emit("views", std::move(views));
}

}  // namespace perspecta::perspective
