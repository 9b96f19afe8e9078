// sink.images: pictures of a small synthetic scene, checked pixel by pixel where it matters.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <cstdlib>

#include <cmath>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/images_sink.hpp"
#include "perspecta/sinks/scene_drawing.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sinks;

fs::path fresh_dir(const std::string& name) { return perspecta::testing::fresh_test_dir("sink-images", name); }

std::string bytes_of(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// A room seen by a camera 1.2 m up, tilted 15 degrees down: floor, back wall at x = 4 m,
// a table top; two people, two objects, lines of sight (one blocked), sides, truth.
struct Scene {
  std::shared_ptr<RgbdFrame> frame = std::make_shared<RgbdFrame>();
  std::shared_ptr<HeadPoses> heads = std::make_shared<HeadPoses>();
  std::shared_ptr<Objects> objects = std::make_shared<Objects>();
  std::shared_ptr<VisibilityMatrix> visibility = std::make_shared<VisibilityMatrix>();
  std::shared_ptr<SideMatrix> sides = std::make_shared<SideMatrix>();
  std::shared_ptr<PointCloud> cloud;
  std::shared_ptr<SceneTruth> truth = std::make_shared<SceneTruth>();
};

Scene make_scene(int width = 320, int height = 240) {
  Scene s;
  RgbdFrame& f = *s.frame;
  f.index = 4;
  f.stamp = 0.133;
  f.T_R_K = camera_mount(1.2, deg2rad(15.0));
  f.intrinsics = Intrinsics{width * 0.82, width * 0.82, (width - 1) / 2.0, (height - 1) / 2.0, width, height};
  f.depth = DepthImage(width, height, 0.0f);
  f.rgb = ColorImage(width, height);
  const Eigen::Isometry3d& T = f.T_R_K;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      // Ray in R; first hit of floor (z = 0), table top (z = 0.75, 1.3 < x < 2.1, |y| < 0.5), wall (x = 4).
      const Eigen::Vector3d d = T.linear() * optical_to_body(f.intrinsics.unproject_optical(u, v, 1.0));
      const Eigen::Vector3d o = T.translation();
      double best = 1e9;
      int what = -1;
      auto hit = [&](double t, int id) {
        if (t > 0 && t < best) best = t, what = id;
      };
      if (d.z() < 0) hit(-o.z() / d.z(), 0);
      if (d.z() < 0) {
        const double t = (0.75 - o.z()) / d.z();
        const Eigen::Vector3d p = o + t * d;
        if (p.x() > 1.3 && p.x() < 2.1 && std::fabs(p.y()) < 0.5) hit(t, 1);
      }
      if (d.x() > 0) hit((4.0 - o.x()) / d.x(), 2);
      if (what < 0) continue;
      const Eigen::Vector3d p_K = T.inverse() * (o + best * d);
      f.depth.at(u, v) = float(p_K.x());
      const std::uint8_t shade = std::uint8_t(std::clamp(230.0 - 30.0 * p_K.x(), 60.0, 230.0));
      const std::uint8_t c[3][3] = {
          {shade, shade, shade}, {40, 90, std::uint8_t(shade)}, {std::uint8_t(shade), 200, 180}};
      for (int k = 0; k < 3; ++k) f.rgb.at(u, v, k) = c[what][k];
    }
  s.cloud = std::make_shared<PointCloud>(cloud_from_frame(f, 2));
  const Eigen::Isometry3d T_K_R = T.inverse();
  // Person 1 across the table looking back at the robot; person 2 on the right looking left.
  auto head = [&](int id, Eigen::Vector3d centre_R, double yaw) {
    HeadPose h;
    h.id = id;
    const Eigen::Isometry3d T_R_H = pose_from_ypr(centre_R, yaw, 0.0, 0.0);
    h.centre_K = T_K_R * centre_R;
    h.T_K_H = T_K_R * T_R_H;
    h.T_K_H.translation() = T_K_R * (centre_R + 0.08 * T_R_H.linear().col(0));
    return h;
  };
  s.heads->index = 4;
  s.heads->T_R_K = T;
  s.heads->heads = {head(1, {2.6, 0.3, 1.25}, kPi - 0.2), head(2, {2.0, -1.0, 1.3}, kPi / 2)};
  s.objects->index = 4;
  s.objects->objects = {Object{0, "mug", {1.7, 0.2, 0.8}, 0.05, 1.0}, Object{1, "box", {1.5, -0.3, 0.8}, 0.06, 1.0}};
  // Visibility: head 1 sees the mug, is blocked before the box; head 2 sees both.
  VisibilityMatrix& m = *s.visibility;
  m.index = 4;
  m.heads = 2;
  m.objects = 2;
  m.head_ids = {1, 2};
  m.object_ids = {0, 1};
  m.object_labels = {"mug", "box"};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      LineOfSight l;
      l.from_K = s.heads->heads[std::size_t(j)].nose_K();
      l.to_K = T_K_R * s.objects->objects[std::size_t(i)].position_R;
      l.visible = !(j == 0 && i == 1);
      l.end_K = l.visible ? l.to_K : l.from_K + 0.5 * (l.to_K - l.from_K);
      m.traces.push_back(l);
    }
  SideMatrix& sd = *s.sides;
  sd.index = 4;
  sd.heads = 2;
  sd.objects = 2;
  sd.head_ids = {1, 2};
  sd.object_ids = {0, 1};
  sd.object_labels = {"mug", "box"};
  sd.sides = {Side::right, Side::left, Side::central, Side::right};
  sd.azimuth_rad = {-0.3, 0.4, 0.0, -0.2};
  s.truth->index = 4;
  s.truth->T_R_K = T;
  s.truth->heads = *s.heads;
  for (auto& h : s.truth->heads.heads) h.T_K_H.translation() += Eigen::Vector3d(0.0, 0.05, 0.0);
  s.truth->objects = *s.objects;
  return s;
}

perspecta::testing::Harness& push_scene(perspecta::testing::Harness& h, const Scene& s, bool with_truth = true) {
  h.push("frame", s.frame).push("heads", s.heads).push("objects", s.objects);
  h.push("visibility", s.visibility).push("sides", s.sides).push("cloud", s.cloud);
  if (with_truth) h.push("truth", s.truth);
  return h;
}

cv::Point2d picture_px(const Intrinsics& K, int scale, const Eigen::Vector3d& p_K) {
  const Eigen::Vector2d px = K.project_optical(body_to_optical(p_K));
  return {(px.x() + 0.5) * scale - 0.5, (px.y() + 0.5) * scale - 0.5};
}

bool near_colour(const cv::Vec3b& a, const cv::Scalar& b, int tol = 40) {
  return std::abs(a[0] - int(b[0])) <= tol && std::abs(a[1] - int(b[1])) <= tol && std::abs(a[2] - int(b[2])) <= tol;
}

TEST(ImagesSink, WritesOverlayDepthAndTopDown) {
  const fs::path d = fresh_dir("all");
  const Scene s = make_scene();
  perspecta::testing::Harness h(std::make_unique<ImagesSink>(), "pictures");
  h.param("path", d.string()).open();
  push_scene(h, s);
  h.tick();
  const cv::Mat overlay = cv::imread((d / "overlay_000000.png").string());
  const cv::Mat depth = cv::imread((d / "depth_000000.png").string());
  const cv::Mat top = cv::imread((d / "topdown_000000.png").string());
  ASSERT_FALSE(overlay.empty());
  ASSERT_FALSE(depth.empty());
  ASSERT_FALSE(top.empty());
  EXPECT_EQ(overlay.cols, 640);  // 320 enlarged twice to reach min_width_px
  EXPECT_GT(overlay.rows, 480);  // legend band below the picture
  EXPECT_EQ(depth.rows, 480);
  EXPECT_GT(depth.cols, 640);  // colour bar on the right
  EXPECT_EQ(top.cols, 60 + 800 + 20);

  const Intrinsics& K = s.frame->intrinsics;
  const Eigen::Isometry3d T_K_R = s.frame->T_R_K.inverse();
  // The mug's marker is drawn in its colour at its projection (object id 0: magenta-ish).
  const cv::Point2d mug = picture_px(K, 2, T_K_R * s.objects->objects[0].position_R);
  EXPECT_TRUE(
      near_colour(overlay.at<cv::Vec3b>(int(std::lround(mug.y)), int(std::lround(mug.x))), cv::Scalar(255, 0, 160)))
      << overlay.at<cv::Vec3b>(int(mug.y), int(mug.x));
  // Head 1 sees the mug (green line) and is blocked on the way to the box (red line).
  auto mid_colour = [&](const LineOfSight& l, double t) {
    const Eigen::Vector3d p = l.from_K + t * ((l.visible ? l.to_K : l.end_K) - l.from_K);
    const cv::Point2d q = picture_px(K, 2, p);
    return overlay.at<cv::Vec3b>(int(std::lround(q.y)), int(std::lround(q.x)));
  };
  EXPECT_TRUE(near_colour(mid_colour(s.visibility->at(0, 0), 0.6), cv::Scalar(40, 190, 40), 70))
      << mid_colour(s.visibility->at(0, 0), 0.6);
  EXPECT_TRUE(near_colour(mid_colour(s.visibility->at(0, 1), 0.6), cv::Scalar(40, 40, 230), 70))
      << mid_colour(s.visibility->at(0, 1), 0.6);
  // Depth: valid pixels are coloured.
  EXPECT_NE(depth.at<cv::Vec3b>(240, 320), cv::Vec3b(0, 0, 0));
}

TEST(ImagesSink, TopDownPutsTheRobotFrameUpright) {
  const Scene s = make_scene();
  SceneInputs in;
  in.heads = s.heads.get();
  in.objects = s.objects.get();
  DrawingOptions opt;
  opt.topdown_extent_m = {0.0, 4.0, -2.0, 2.0};  // 4 m square: 200 px per metre
  const ColorImage im = draw_topdown(in, opt);
  ASSERT_EQ(im.width, 880);
  // Object "box" (id 1) at x = 1.5, y = -0.3: column 60 + (2 + 0.3) * 200 = 520, row 40 + (4 - 1.5) * 200 = 540.
  const std::uint8_t* box = &im.at(520, 540);
  EXPECT_TRUE(near_colour(cv::Vec3b(box[0], box[1], box[2]), cv::Scalar(0, 220, 255), 40))
      << "box pixel " << int(box[0]) << " " << int(box[1]) << " " << int(box[2]);
  // Head 2 at x = 2.0, y = -1.0 (filled disc in its colour, magenta): column 660, row 440.
  const std::uint8_t* h2 = &im.at(660, 440);
  EXPECT_TRUE(near_colour(cv::Vec3b(h2[0], h2[1], h2[2]), cv::Scalar(200, 0, 200), 40))
      << "head pixel " << int(h2[0]) << " " << int(h2[1]) << " " << int(h2[2]);
  // Forward is up: the robot origin (x = 0) is on the bottom edge, row 840.
  const std::uint8_t* far_field = &im.at(390, 100);  // x = 3.7 m, y = 0.35 m: empty, white
  EXPECT_EQ(int(far_field[0]) + far_field[1] + far_field[2], 3 * 255);
}

TEST(ImagesSink, ByteIdenticalAcrossRuns) {
  const fs::path d = fresh_dir("deterministic");
  const Scene s = make_scene();
  for (const char* run : {"a", "b"}) {
    perspecta::testing::Harness h(std::make_unique<ImagesSink>(), "pictures");
    h.param("path", (d / run).string()).open();
    push_scene(h, s);
    h.tick();
    h.finish();
  }
  for (const char* f : {"overlay_000000.png", "depth_000000.png", "topdown_000000.png"}) {
    const std::string a = bytes_of(d / "a" / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_EQ(a, bytes_of(d / "b" / f)) << f;
  }
}

TEST(ImagesSink, ImagesAreWrittenAsTheyAre) {
  const fs::path d = fresh_dir("as-is");
  auto im = std::make_shared<ImageMessage>();
  im->name = "view of H1";
  im->image = ColorImage(5, 4);
  for (std::size_t i = 0; i < im->image.data.size(); ++i) im->image.data[i] = std::uint8_t(i * 7);
  auto set = std::make_shared<ImageSet>();
  set->names = {"left", ""};
  set->images = {ColorImage(3, 2, 9), ColorImage(2, 2, 200)};
  perspecta::testing::Harness h(std::make_unique<ImagesSink>(), "pictures");
  h.param("path", d.string()).open();
  h.push("image", im).push("images", set);
  h.tick();
  const cv::Mat back = cv::imread((d / "view_of_H1_000000.png").string());
  ASSERT_FALSE(back.empty());
  ASSERT_EQ(back.cols, 5);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 5; ++u)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at<cv::Vec3b>(v, u)[c], im->image.at(u, v, c));
  EXPECT_TRUE(fs::exists(d / "left_000000.png"));
  EXPECT_TRUE(fs::exists(d / "image1_000000.png"));
  EXPECT_FALSE(fs::exists(d / "overlay_000000.png"));  // no frame this tick
  EXPECT_FALSE(fs::exists(d / "topdown_000000.png"));  // nothing to plot
}

TEST(ImagesSink, WriteListAndDepthOnlyFrames) {
  const fs::path d = fresh_dir("depth-only");
  Scene s = make_scene(160, 120);
  s.frame->rgb = ColorImage();
  perspecta::testing::Harness h(std::make_unique<ImagesSink>(), "pictures");
  h.param("path", d.string()).param("write", std::vector<std::string>{"overlay"}).open();
  h.push("frame", s.frame).push("heads", s.heads);
  h.tick();
  const cv::Mat overlay = cv::imread((d / "overlay_000000.png").string());
  ASSERT_FALSE(overlay.empty());
  EXPECT_EQ(overlay.cols, 640);  // 160 x 4
  EXPECT_FALSE(fs::exists(d / "depth_000000.png"));
  EXPECT_FALSE(fs::exists(d / "topdown_000000.png"));
}

TEST(ImagesSink, BadParametersAreRejected) {
  for (auto [key, value] :
       std::vector<std::pair<std::string, ParamValue>>{{"depth_range_m", std::vector<double>{3.0, 1.0}},
                                                       {"topdown_extent_m", std::vector<double>{0, 1, 2}},
                                                       {"write", std::vector<std::string>{"overlay", "movie"}}}) {
    perspecta::testing::Harness h(std::make_unique<ImagesSink>(), "pictures");
    h.param(key, value);
    EXPECT_THROW(h.open(), InvalidInput) << key;
  }
}

// write_png (png_writer, shared with sink.trajectory): the pixels as they are, in BGR; a file it
// cannot write and an empty image are errors naming the file.
TEST(WritePng, WritesThePixelsAndNamesTheFileItCannotWrite) {
  const fs::path d = fresh_dir("write-png");
  ColorImage im(3, 2);
  for (std::size_t k = 0; k < im.data.size(); ++k) im.data[k] = std::uint8_t(10 * k + 1);
  write_png(d / "p.png", im);
  const cv::Mat back = cv::imread((d / "p.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(back.cols, 3);
  ASSERT_EQ(back.rows, 2);
  for (int v = 0; v < 2; ++v)
    for (int u = 0; u < 3; ++u)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at<cv::Vec3b>(v, u)[c], im.at(u, v, c)) << u << "," << v << "," << c;
  const fs::path missing = d / "no_such_folder" / "p.png";
  try {
    write_png(missing, im);
    ADD_FAILURE() << "no error for " << missing;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  try {
    write_png(d / "empty.png", ColorImage());
    ADD_FAILURE() << "no error for an empty image";
  } catch (const RuntimeFailure& e) {
    EXPECT_NE(std::string(e.what()).find("empty.png: nothing to write"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(d / "empty.png"));
}

}  // namespace

// The sink role's conformance suite (perspecta/testing/conformance/sink.hpp).
#include "../sink_test_messages.hpp"
#include "perspecta/testing/conformance/sink.hpp"

using perspecta::testing::conformance::SinkConformance;

INSTANTIATE_TEST_SUITE_P(Images, SinkConformance,
                         ::testing::Values(perspecta::testing::conformance::SinkCase{
                             "images", [] { return std::make_unique<ImagesSink>(); },
                             [](perspecta::testing::Harness& h, int t) {
                               const perspecta_test::SinkTick m = perspecta_test::sink_tick(t);
                               h.push("frame", m.frame).push("heads", m.heads).push("objects", m.objects);
                               h.push("images", m.views);
                             }}),
                         perspecta::testing::conformance::sink_case_name);
