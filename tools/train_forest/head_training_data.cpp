#include "head_training_data.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <thread>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/release_convention.hpp"
#include "perspecta/head_pose/viewpoint_normaliser.hpp"
#include "perspecta/synthetic/depth_noise.hpp"
#include "perspecta/synthetic/makehuman_head.hpp"
#include "perspecta/synthetic/parametric_head.hpp"
#include "perspecta/synthetic/renderer.hpp"

namespace perspecta::head_pose {

namespace {

using synthetic::HeadModel;
using synthetic::Mesh;

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

struct Rng {
  explicit Rng(std::uint64_t s) : g(s) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(g() >> 11) * (1.0 / 9007199254740992.0); }
  int below(int n) { return n <= 1 ? 0 : int(g() % std::uint64_t(n)); }
  bool chance(double p) { return uniform(0, 1) < p; }
  std::mt19937_64 g;
};

// A random MakeHuman head: a mix of one or two macro targets (ethnicity, gender, age)
// and several local head and face shape targets.
synthetic::MakeHumanHeadOptions random_makehuman(Rng& r, const std::vector<std::string>& targets) {
  std::vector<std::string> macro, local;
  for (const std::string& t : targets) {
    if (t.rfind("macrodetails/", 0) == 0) {
      if (t.find("child") == std::string::npos) macro.push_back(t);
      continue;
    }
    const bool shape = t.rfind("head/", 0) == 0 || t.rfind("nose/", 0) == 0 || t.rfind("chin/", 0) == 0 ||
                       t.rfind("cheek/", 0) == 0 || t.rfind("forehead/", 0) == 0 || t.rfind("mouth/", 0) == 0 ||
                       t.rfind("ears/", 0) == 0 || t.rfind("neck/", 0) == 0;
    if (shape && t.find("trans-") == std::string::npos && t.find("angle-") == std::string::npos) local.push_back(t);
  }
  synthetic::MakeHumanHeadOptions o;
  if (!macro.empty()) {
    const double w = r.uniform(0.4, 1.0);
    o.targets[macro[std::size_t(r.below(int(macro.size())))]] += w;
    if (r.chance(0.5)) o.targets[macro[std::size_t(r.below(int(macro.size())))]] += r.uniform(0.0, 1.0 - w);
  }
  const int n_local = 3 + r.below(6);
  for (int k = 0; k < n_local && !local.empty(); ++k) o.targets[local[std::size_t(r.below(int(local.size())))]] = r.uniform(0.2, 0.9);
  return o;
}

synthetic::ParametricHeadOptions random_parametric(Rng& r) {
  synthetic::ParametricHeadOptions o;
  o.depth_m *= r.uniform(0.9, 1.1);
  o.width_m *= r.uniform(0.9, 1.1);
  o.height_m *= r.uniform(0.9, 1.1);
  o.nose_length_m *= r.uniform(0.7, 1.3);
  o.nose_width_m *= r.uniform(0.8, 1.2);
  o.resolution = 40;
  return o;
}

struct Rendered {
  DepthImage depth;
  Intrinsics K;
  ReleasePose pose;
  Eigen::Vector3d nose_G = Eigen::Vector3d::Zero();
  bool makehuman = false;
  std::vector<std::uint16_t> label;
};

constexpr std::uint16_t kHeadLabel = 1, kBodyLabel = 2, kClutterLabel = 3;

struct ChosenHead {
  HeadModel model;
  bool makehuman = false;
};

ChosenHead choose_head(Rng& r, const TrainingDataOptions& o, const synthetic::MakeHumanHeadBuilder* builder,
                       const std::vector<std::string>& targets) {
  ChosenHead h;
  if (builder && !r.chance(o.parametric_fraction)) {
    h.model = builder->build(random_makehuman(r, targets));
    h.makehuman = true;
  } else {
    h.model = synthetic::make_parametric_head(random_parametric(r));
  }
  return h;
}

// The person's torso and arms and the clutter around them, placed relative to an upright
// frame F at the head centre (x towards the camera, y the person's left, z up) given in X.
struct Props {
  Mesh body, arm;
  std::vector<Mesh> clutter;
  std::vector<Eigen::Isometry3d> arm_poses, clutter_poses;   // in X

  void add_to(std::vector<synthetic::RenderItem>& items, const Eigen::Isometry3d& T_C_X,
              const Eigen::Isometry3d& T_X_B) const {
    items.push_back({&body, T_C_X * T_X_B, nullptr, false, kBodyLabel});
    for (const Eigen::Isometry3d& T : arm_poses) items.push_back({&arm, T_C_X * T, nullptr, false, kBodyLabel});
    for (std::size_t k = 0; k < clutter.size(); ++k)
      items.push_back({&clutter[k], T_C_X * clutter_poses[k], nullptr, false, kClutterLabel});
  }
};

// Returns T_X_B (the body's pose); body_yaw turns the torso about F's vertical.
Eigen::Isometry3d make_props(Rng& r, const TrainingDataOptions& o, const Eigen::Isometry3d& T_X_F, double body_yaw,
                             Props& p) {
  const Eigen::Vector3d body_size(r.uniform(0.2, 0.28), r.uniform(0.36, 0.48), 0.55);
  // Box or rounded torso; arms hanging or reaching forward (hard negatives: rounded body parts).
  p.body = r.chance(0.5) ? synthetic::make_box(body_size) : synthetic::make_ellipsoid(body_size / 2, 24, 12);
  const double neck = r.uniform(0.15, 0.2);
  const Eigen::Isometry3d T_F_B = pose_from_ypr(Eigen::Vector3d::Zero(), body_yaw, 0, 0) *
                                  Eigen::Translation3d(-0.03, 0, -neck - body_size.z() / 2);
  p.arm = synthetic::make_cylinder(r.uniform(0.04, 0.06), r.uniform(0.45, 0.6), 16);
  for (double side : {1.0, -1.0}) {
    if (!r.chance(0.6)) continue;
    // Shoulder joint, then the arm's axis (cylinder z) down, forward or across.
    const Eigen::Vector3d shoulder(-0.03, side * (body_size.y() / 2 + 0.04), -neck - 0.05);
    const double lift = deg2rad(r.uniform(0, 100)), swing = deg2rad(r.uniform(-40, 40));
    const Eigen::Isometry3d T_F_S = pose_from_ypr(Eigen::Vector3d::Zero(), body_yaw, 0, 0) *
                                    Eigen::Translation3d(shoulder) *
                                    pose_from_ypr(Eigen::Vector3d::Zero(), swing, kPi - lift, 0);
    // The cylinder is centred on its axis: move it half its length along the axis.
    p.arm_poses.push_back(T_X_F * T_F_S * Eigen::Translation3d(0, 0, 0.25));
  }
  // Clutter: a wall behind, boxes, cylinders and balls near the person (head-sized balls
  // and rounded shapes are the negatives the forest must tell from faces).
  if (r.chance(o.clutter_probability * 0.6)) {
    p.clutter.push_back(synthetic::make_box({0.02, 3.0, 3.0}));
    p.clutter_poses.push_back(T_X_F * pose_from_ypr({-r.uniform(0.25, 0.5), 0, 0}, deg2rad(r.uniform(-30, 30)), 0, 0));
  }
  const int n_objects = r.chance(o.clutter_probability) ? 1 + r.below(3) : 0;
  for (int k = 0; k < n_objects; ++k) {
    const int kind = r.below(3);
    if (kind == 0)
      p.clutter.push_back(synthetic::make_box({r.uniform(0.1, 0.5), r.uniform(0.1, 0.5), r.uniform(0.1, 0.6)}));
    else if (kind == 1)
      p.clutter.push_back(synthetic::make_cylinder(r.uniform(0.03, 0.15), r.uniform(0.1, 0.5), 20));
    else
      p.clutter.push_back(synthetic::make_sphere(r.uniform(0.05, 0.13), 20, 12));
    const double side = r.chance(0.5) ? 1 : -1;
    p.clutter_poses.push_back(T_X_F * pose_from_ypr({r.uniform(-0.2, 0.35), side * r.uniform(0.22, 0.55), r.uniform(-0.5, 0.15)},
                                                    deg2rad(r.uniform(-45, 45)), deg2rad(r.uniform(-30, 30)), 0));
  }
  return T_X_F * T_F_B;
}

Rendered render_camera_view(const TrainingDataOptions& o, const synthetic::MakeHumanHeadBuilder* builder,
                            const std::vector<std::string>& targets, int index) {
  Rng r(mix(o.seed * 0x100000001B3ULL + std::uint64_t(index)));
  Rendered out;
  const ChosenHead head = choose_head(r, o, builder, targets);
  out.makehuman = head.makehuman;
  out.nose_G = head.model.nose_G;

  // Pose in the release's convention (Biwi-like ranges), head centre in front of the camera.
  out.pose.pitch_deg = r.uniform(-o.pitch_deg, o.pitch_deg);
  out.pose.yaw_deg = r.uniform(-o.yaw_deg, o.yaw_deg);
  out.pose.roll_deg = r.uniform(-o.roll_deg, o.roll_deg);
  const double z = r.uniform(o.min_distance_m, o.max_distance_m);
  out.pose.centre_mm = 1000.0 * Eigen::Vector3d(r.uniform(-o.lateral_m, o.lateral_m),
                                                r.uniform(-o.lateral_m, o.lateral_m), z);
  // G has H's axes (x out of the face, y left, z up): R_opt_G = R_opt_M R_M_H.
  Eigen::Isometry3d T_C_G = Eigen::Isometry3d::Identity();
  T_C_G.linear() = release_rotation(out.pose.pitch_deg, out.pose.yaw_deg, out.pose.roll_deg) * R_M_H();
  T_C_G.translation() = out.pose.centre_mm / 1000.0;

  // Torso: upright in the camera's vertical, turned part of the way with the head, as the
  // synthetic world places bodies (box below and behind the head centre).
  const double body_yaw = deg2rad(-out.pose.yaw_deg) * r.uniform(0.0, 0.7) + deg2rad(r.uniform(-10, 10));
  Eigen::Isometry3d T_C_F = Eigen::Isometry3d::Identity();   // a "facing the camera" upright frame at the head
  T_C_F.linear() = R_M_H();
  T_C_F.translation() = T_C_G.translation();
  Props props;
  const Eigen::Isometry3d T_C_B = make_props(r, o, T_C_F, body_yaw, props);
  std::vector<synthetic::RenderItem> items;
  items.push_back({&head.model.mesh, T_C_G, nullptr, true, kHeadLabel});
  props.add_to(items, Eigen::Isometry3d::Identity(), T_C_B);

  // Render only a window around the head: the intrinsics of the full 640x480 Kinect-like
  // camera (Biwi's), shifted to the window.
  const Intrinsics full{575.816, 575.816, 320.0, 240.0, 640, 480};
  const Eigen::Vector2d c = full.project_optical(T_C_G.translation());
  const int crop = std::min(o.samples.crop, 480);
  const int x0 = std::clamp(int(std::lround(c.x())) - crop / 2, 0, full.width - crop);
  const int y0 = std::clamp(int(std::lround(c.y())) - crop / 2, 0, full.height - crop);
  out.K = Intrinsics{full.fx, full.fy, full.cx - x0, full.cy - y0, crop, crop};
  synthetic::RenderBuffers buf;
  synthetic::Renderer(out.K).render(items, synthetic::Shading{}, buf);
  if (o.noise) {
    synthetic::DepthNoiseParams noise;
    synthetic::apply_depth_noise(buf.depth, buf.cos_incidence, out.K, noise, mix(o.seed + 7), index);
  }
  out.depth = std::move(buf.depth);
  out.label = std::move(buf.label.data);
  return out;
}

// The normalised view (see the header): the robot's camera image, moved into P around an
// anchor found as head_pose.normalise finds it, in a crop x crop window around the head.
NormalisedSample normalised_sample(const TrainingDataOptions& o, const synthetic::MakeHumanHeadBuilder* builder,
                                   const std::vector<std::string>& targets, int index) {
  const NormalisedViewOptions& n = o.normalised;
  Rng r(mix(o.seed * 0x100000001B3ULL + std::uint64_t(index)) ^ 0x6E6F726D616C6973ULL);
  NormalisedSample out;
  const ChosenHead head = choose_head(r, o, builder, targets);
  out.makehuman = head.makehuman;
  out.nose_G = head.model.nose_G;

  // The synthetic world's camera on the paper's mount (varied a little), head in view.
  const Intrinsics K_cam{};
  const Eigen::Isometry3d T_R_K =
      camera_mount(0.575 + r.uniform(-n.camera_height_jitter_m, n.camera_height_jitter_m),
                   deg2rad(26.0 + r.uniform(-n.camera_tilt_jitter_deg, n.camera_tilt_jitter_deg)));
  Eigen::Isometry3d T_K_C = Eigen::Isometry3d::Identity();
  T_K_C.linear() = R_body_optical();
  const Eigen::Isometry3d T_C_R = (T_R_K * T_K_C).inverse();
  Eigen::Vector3d c_R = Eigen::Vector3d::Zero();
  for (int attempt = 0;; ++attempt) {
    c_R = {r.uniform(n.min_distance_m, n.max_distance_m), r.uniform(-n.lateral_m, n.lateral_m),
           r.uniform(n.min_height_m, n.max_height_m)};
    const Eigen::Vector3d c_C = T_C_R * c_R;
    const Eigen::Vector2d px = K_cam.project_optical(c_C);
    if (c_C.z() > 0.6 && px.x() > 50 && px.x() < K_cam.width - 50 && px.y() > 50 && px.y() < K_cam.height - 50) break;
    if (attempt > 1000) throw InvalidInput("training data: no head position in the camera's view for these ranges");
  }
  // Facing the robot (-x of R) turned by yaw, pitched (down > 0) and rolled: Eq. 10 angles of G in R.
  const double yaw = deg2rad(r.uniform(-n.yaw_deg, n.yaw_deg));
  const double pitch = deg2rad(r.uniform(n.min_pitch_deg, n.max_pitch_deg));
  const double roll = deg2rad(r.uniform(-n.roll_deg, n.roll_deg));
  const Eigen::Isometry3d T_R_G = pose_from_ypr(c_R, kPi + yaw, pitch, roll);
  const Eigen::Isometry3d T_R_F = pose_from_ypr(c_R, kPi, 0, 0);   // upright, facing the robot
  const double body_yaw = yaw * r.uniform(0.0, 0.7) + deg2rad(r.uniform(-10, 10));
  Props props;
  const Eigen::Isometry3d T_R_B = make_props(r, o, T_R_F, body_yaw, props);
  // A table between the robot and the person, its top below the head.
  Mesh table;
  Eigen::Isometry3d T_R_T = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  const bool has_table = r.chance(n.table_probability);
  if (has_table) {
    size = Eigen::Vector3d(r.uniform(0.6, 1.4), r.uniform(0.8, 1.6), 0.75);
    const double top = c_R.z() - r.uniform(0.3, 0.55), edge = c_R.x() - r.uniform(0.2, 0.5);
    table = synthetic::make_box(size);
    T_R_T.translation() = Eigen::Vector3d(edge - size.x() / 2, c_R.y() + r.uniform(-0.3, 0.3), top - size.z() / 2);
  }
  // Objects on the table (bottles, boxes, balls: tops head_pose.normalise may anchor on).
  std::vector<Mesh> on_table;
  std::vector<Eigen::Isometry3d> on_table_poses;
  if (has_table && n.table_objects > 0) {
    const Eigen::Vector3d t = T_R_T.translation();
    const double top = t.z() + size.z() / 2;
    const int count = 1 + r.below(n.table_objects);
    for (int k = 0; k < count; ++k) {
      const int kind = r.below(3);
      double h = 0;
      if (kind == 0) {
        h = r.uniform(0.08, 0.3);
        on_table.push_back(synthetic::make_cylinder(r.uniform(0.03, 0.06), h, 20));
      } else if (kind == 1) {
        h = r.uniform(0.04, 0.35);
        on_table.push_back(synthetic::make_box({r.uniform(0.05, 0.2), r.uniform(0.05, 0.25), h}));
      } else {
        h = 2 * r.uniform(0.04, 0.09);
        on_table.push_back(synthetic::make_sphere(h / 2, 20, 12));
      }
      // Anywhere on the top, at most 0.4 m sideways of the person.
      const double reach_x = size.x() / 2 - 0.1;
      on_table_poses.push_back(pose_from_ypr({t.x() + r.uniform(-reach_x, reach_x), c_R.y() + r.uniform(-0.4, 0.4), top + h / 2},
                                             deg2rad(r.uniform(-90, 90)), 0, 0));
    }
  }
  std::vector<synthetic::RenderItem> items;
  items.push_back({&head.model.mesh, T_C_R * T_R_G, nullptr, true, kHeadLabel});
  props.add_to(items, T_C_R, T_R_B);
  if (has_table) items.push_back({&table, T_C_R * T_R_T, nullptr, false, kClutterLabel});
  for (std::size_t k = 0; k < on_table.size(); ++k)
    items.push_back({&on_table[k], T_C_R * on_table_poses[k], nullptr, false, kClutterLabel});

  synthetic::RenderBuffers buf;
  synthetic::Renderer(K_cam).render(items, synthetic::Shading{}, buf);
  if (o.noise)
    synthetic::apply_depth_noise(buf.depth, buf.cos_incidence, K_cam, synthetic::DepthNoiseParams{}, mix(o.seed + 7),
                                 index);
  RgbdFrame frame;
  frame.intrinsics = K_cam;
  frame.T_R_K = T_R_K;
  frame.depth = std::move(buf.depth);

  // The anchor: the head top head_pose.normalise finds nearest the head, or a skeleton-like
  // noisy head centre (mode skeleton, or no top found).
  const NormaliserParams defaults;
  const ViewpointNormaliser anchoring([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, defaults);
  std::optional<Eigen::Vector3d> anchor_R;
  // A decoy view: the anchor is a top that is not this head's (an object, the body, clutter),
  // as head_tops finds them; the view then holds negatives only (and maybe part of the head).
  out.decoy = n.decoy_fraction > 0 && r.chance(n.decoy_fraction);
  if (out.decoy) {
    std::vector<Eigen::Vector3d> others;
    for (const Eigen::Vector3d& t : anchoring.head_tops(frame))
      if ((t - c_R).norm() > defaults.accept_radius_m + 0.1) others.push_back(t);
    if (others.empty())
      out.decoy = false;
    else
      anchor_R = others[std::size_t(r.below(int(others.size())))];
  }
  if (!out.decoy && r.chance(n.head_top_anchor_fraction)) {
    for (const Eigen::Vector3d& t : anchoring.head_tops(frame))
      if ((t - c_R).norm() < defaults.accept_radius_m && (!anchor_R || (t - c_R).norm() < (*anchor_R - c_R).norm()))
        anchor_R = t;
  }
  const double s = n.skeleton_noise_m;
  if (!anchor_R) anchor_R = c_R + Eigen::Vector3d(r.uniform(-s, s), r.uniform(-s, s), r.uniform(-s, s));
  const Eigen::Isometry3d T_P_R = anchoring.T_R_P(*anchor_R).inverse();
  out.anchor_R = *anchor_R;
  out.T_R_G = T_R_G;

  // Label in P (the virtual camera's body frame), in the release's convention.
  HeadPose truth_P;
  truth_P.centre_K = T_P_R * c_R;
  truth_P.T_K_H = T_P_R * T_R_G;
  out.pose = release_from_head_pose(truth_P);

  // Splat into a window of the virtual camera around the head; a second splat of the head's
  // pixels alone labels the window (head where both agree).
  const Intrinsics& V = defaults.virtual_K;
  const Eigen::Vector2d c =
      out.decoy ? Eigen::Vector2d(V.cx, V.cy) : V.project_optical(out.pose.centre_mm / 1000.0);   // decoy: the anchor
  const int crop = std::min({o.samples.crop, V.width, V.height});
  const int x0 = std::clamp(int(std::lround(c.x())) - crop / 2, 0, V.width - crop);
  const int y0 = std::clamp(int(std::lround(c.y())) - crop / 2, 0, V.height - crop);
  NormaliserParams window = defaults;
  window.virtual_K = Intrinsics{V.fx, V.fy, V.cx - x0, V.cy - y0, crop, crop};
  const ViewpointNormaliser render([](std::shared_ptr<const RgbdFrame>) { return HeadPoses{}; }, window);
  const Eigen::Isometry3d T_P_K = T_P_R * T_R_K;
  const Eigen::Vector3d anchor_K = T_R_K.inverse() * *anchor_R;
  RgbdFrame head_only = frame;
  for (std::size_t i = 0; i < head_only.depth.data.size(); ++i)
    if (buf.label.data[i] != kHeadLabel) head_only.depth.data[i] = 0.f;
  out.depth = render.render_from(frame, T_P_K, anchor_K).depth;
  const DepthImage head_depth = render.render_from(head_only, T_P_K, anchor_K).depth;
  out.K = window.virtual_K;
  out.label.assign(out.depth.data.size(), 0);
  for (std::size_t i = 0; i < out.label.size(); ++i)
    if (head_depth.data[i] > 0.f && std::abs(head_depth.data[i] - out.depth.data[i]) < 0.01f) out.label[i] = kHeadLabel;
  out.camera = std::move(frame);
  return out;
}

Rendered render_normalised_view(const TrainingDataOptions& o, const synthetic::MakeHumanHeadBuilder* builder,
                                const std::vector<std::string>& targets, int index) {
  NormalisedSample n = normalised_sample(o, builder, targets, index);
  Rendered out;
  out.depth = std::move(n.depth);
  out.K = n.K;
  out.pose = n.pose;
  out.nose_G = n.nose_G;
  out.makehuman = n.makehuman;
  out.label = std::move(n.label);
  return out;
}

Rendered render_one(const TrainingDataOptions& o, const synthetic::MakeHumanHeadBuilder* builder,
                    const std::vector<std::string>& targets, int index) {
  return o.views == TrainingViews::normalised ? render_normalised_view(o, builder, targets, index)
                                              : render_camera_view(o, builder, targets, index);
}

// The MakeHuman head builder and its targets (none without makehuman_dir).
struct HeadSource {
  explicit HeadSource(const std::filesystem::path& dir) {
    if (dir.empty()) return;
    builder = std::make_unique<synthetic::MakeHumanHeadBuilder>(dir);
    targets = builder->available_targets();
  }
  std::unique_ptr<synthetic::MakeHumanHeadBuilder> builder;
  std::vector<std::string> targets;
};

}  // namespace

NormalisedSample render_normalised_sample(const TrainingDataOptions& options, int index) {
  const HeadSource heads(options.makehuman_dir);
  return normalised_sample(options, heads.builder.get(), heads.targets, index);
}

std::vector<ValidationImage> render_validation_images(const TrainingDataOptions& options, int count) {
  TrainingDataOptions o = options;
  o.samples.crop = 480;   // the whole height; the window is shifted into a 640x480 image below
  const HeadSource heads(o.makehuman_dir);
  const synthetic::MakeHumanHeadBuilder* builder = heads.builder.get();
  const std::vector<std::string>& targets = heads.targets;
  std::vector<ValidationImage> out;
  for (int i = 0; i < count; ++i) {
    Rendered r = render_one(o, builder, targets, i);
    ValidationImage v;
    v.K = Intrinsics{575.816, 575.816, 320.0, 240.0, 640, 480};
    v.depth = DepthImage(640, 480, 0.f);
    const int x0 = int(std::lround(v.K.cx - r.K.cx)), y0 = int(std::lround(v.K.cy - r.K.cy));
    for (int y = 0; y < r.K.height; ++y)
      for (int x = 0; x < r.K.width; ++x)
        if (v.depth.contains(x0 + x, y0 + y)) v.depth.at(x0 + x, y0 + y) = r.depth.at(x, y);
    v.truth = r.pose;
    out.push_back(std::move(v));
  }
  return out;
}

TrainingData render_training_data(const TrainingDataOptions& o, const std::function<void(int, int)>& progress) {
  if (o.images < 1) throw InvalidInput("training data: images must be >= 1");
  const HeadSource heads(o.makehuman_dir);
  const synthetic::MakeHumanHeadBuilder* builder = heads.builder.get();
  const std::vector<std::string>& targets = heads.targets;
  std::vector<Rendered> rendered(std::size_t(o.images));
  std::atomic<int> next{0}, done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  const auto worker = [&] {
    for (int i; (i = next.fetch_add(1)) < o.images;) {
      try {
        rendered[std::size_t(i)] = render_one(o, builder, targets, i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      done.fetch_add(1);
    }
  };
  const int threads = o.threads > 0 ? o.threads : int(std::max(1u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 0; t < std::min(threads, o.images); ++t) pool.emplace_back(worker);
  while (done.load() < o.images) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    if (progress) progress(done.load(), o.images);
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);

  TrainingData data;
  for (int i = 0; i < o.images; ++i) {
    const Rendered& im = rendered[std::size_t(i)];
    // The crop already frames the head: the sample window spans the whole rendered image.
    const int w = im.K.width;
    const auto is_head = [&](int u, int v) { return im.label[std::size_t(v) * w + u] == kHeadLabel; };
    SampleOptions so = o.samples;
    so.crop = std::max(im.K.width, im.K.height);
    add_training_image(data.set, im.depth, im.K, im.pose, so, mix(o.seed ^ (std::uint64_t(i) << 20)), is_head);
    data.mean_nose_G += im.nose_G / double(o.images);
    (im.makehuman ? data.makehuman_heads : data.parametric_heads) += 1;
    rendered[std::size_t(i)] = Rendered{};
  }
  return data;
}

}  // namespace perspecta::head_pose
