// The ROS 2 message encoders of sink.mcap (plugins/sinks/mcap/ros2_messages.cpp): the CDR
// layout, the ros2msg schema texts as rosbag2 writes them, and each message decoded again by
// perspecta_cdr's generic decoder from that schema text. (The same bytes are checked against
// @foxglove/rosmsg2-serialization in test_mcap_sink.cpp and test_ros2_round_trip.cpp.)
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "perspecta/cdr/cdr_decoder.hpp"
#include "perspecta/cdr/cdr_writer.hpp"
#include "perspecta/cdr/msg_definition.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sinks/ros2_messages.hpp"

using namespace perspecta;
namespace ros2 = perspecta::sinks::ros2;

namespace {

// Runs an encoder into a fresh CdrWriter and returns the bytes.
template <typename Encode>
std::vector<std::uint8_t> encoded(Encode&& encode) {
  cdr::CdrWriter w;
  encode(w);
  return w.take();
}

cdr::Value decode(const std::string& type, const std::vector<std::uint8_t>& bytes) {
  cdr::MessageRegistry registry;
  registry.add_definition(type, ros2::definition(type));
  EXPECT_TRUE(registry.missing_types().empty()) << type;
  EXPECT_EQ(cdr::cdr_consumed(registry, type, bytes.data(), bytes.size()), bytes.size()) << type;
  return cdr::decode_cdr(registry, type, bytes.data(), bytes.size());
}

float float_at(const std::vector<std::uint8_t>& data, std::size_t offset) {
  float f;
  std::memcpy(&f, data.data() + offset, 4);
  return f;
}

}  // namespace

TEST(CdrWriter, AlignsEachPrimitiveToItsSizeAfterTheEncapsulationHeader) {
  cdr::CdrWriter w;
  w.u8(7);
  w.f64(1.0);    // 7 bytes of padding: offset 8 from the header's end
  w.u8(1);
  w.u32(0x01020304);  // 3 bytes of padding
  w.string("ab");
  const std::vector<std::uint8_t> expected = {0, 1, 0, 0,  7, 0, 0, 0, 0, 0, 0, 0,  0, 0, 0, 0, 0, 0, 0xF0, 0x3F,
                                              1, 0, 0, 0,  4, 3, 2, 1,  3, 0, 0, 0, 'a', 'b', 0};
  EXPECT_EQ(w.bytes(), expected);
}

TEST(Ros2Messages, DefinitionsAreLaidOutAsRosbag2WritesThem) {
  // rosbag2 (LocalMessageDefinitionSource): the type's text; then, depth first and in sorted
  // order, each type it names, after "\n", 80 '=' and "MSG: pkg/Name".
  const std::string bar = std::string(80, '=');
  EXPECT_EQ(ros2::definition(ros2::kImage),
            "std_msgs/Header header\nuint32 height\nuint32 width\nstring encoding\nuint8 is_bigendian\nuint32 step\n"
            "uint8[] data\n\n" + bar + "\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n\n" +
                bar + "\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n");
  auto msg_lines = [](const std::string& text) {
    std::vector<std::string> out;
    for (std::size_t at = text.find("\nMSG: "); at != std::string::npos; at = text.find("\nMSG: ", at + 1)) {
      out.push_back(text.substr(at + 6, text.find('\n', at + 6) - at - 6));
    }
    return out;
  };
  EXPECT_EQ(msg_lines(ros2::definition(ros2::kTfMessage)),
            (std::vector<std::string>{"geometry_msgs/TransformStamped", "geometry_msgs/Transform", "geometry_msgs/Quaternion",
                                      "geometry_msgs/Vector3", "std_msgs/Header", "builtin_interfaces/Time"}));
  EXPECT_EQ(msg_lines(ros2::definition(ros2::kCameraInfo)),
            (std::vector<std::string>{"sensor_msgs/RegionOfInterest", "std_msgs/Header", "builtin_interfaces/Time"}));
  EXPECT_EQ(msg_lines(ros2::definition(ros2::kPointCloud2)),
            (std::vector<std::string>{"sensor_msgs/PointField", "std_msgs/Header", "builtin_interfaces/Time"}));
}

TEST(Ros2Messages, ColourImageIsRgb8WithItsHeader) {
  ColorImage bgr(3, 2, 0);
  bgr.at(0, 0, 0) = 10;  // B
  bgr.at(0, 0, 1) = 20;  // G
  bgr.at(0, 0, 2) = 30;  // R
  bgr.at(2, 1, 2) = 99;
  const auto v = decode(ros2::kImage, encoded([&](cdr::CdrWriter& w) { ros2::image(w, bgr, 12.25, "K_optical"); }));
  EXPECT_EQ(v["header"]["stamp"]["sec"].integer(), 12);
  EXPECT_EQ(v["header"]["stamp"]["nanosec"].integer(), 250000000);
  EXPECT_EQ(v["header"]["frame_id"].text(), "K_optical");
  EXPECT_EQ(v["width"].integer(), 3);
  EXPECT_EQ(v["height"].integer(), 2);
  EXPECT_EQ(v["encoding"].text(), "rgb8");
  EXPECT_EQ(v["is_bigendian"].integer(), 0);
  EXPECT_EQ(v["step"].integer(), 9);
  const auto& data = v["data"].bytes;
  ASSERT_EQ(data.size(), 18u);
  EXPECT_EQ(data[0], 30);
  EXPECT_EQ(data[1], 20);
  EXPECT_EQ(data[2], 10);
  EXPECT_EQ(data[15], 99);  // pixel (2, 1), red first
}

TEST(Ros2Messages, DepthIs32FC1MetresOr16UC1Millimetres) {
  DepthImage depth(2, 2, 1.5f);
  depth.at(1, 0) = 0.0f;     // invalid
  depth.at(0, 1) = 70.0f;    // past 16UC1's 65.535 m
  depth.at(1, 1) = 0.0004f;  // rounds to 0 mm
  const auto f = decode(ros2::kImage, encoded([&](cdr::CdrWriter& w) { ros2::depth_image(w, depth, 1.0, "K_optical", ros2::DepthEncoding::Float32); }));
  EXPECT_EQ(f["encoding"].text(), "32FC1");
  EXPECT_EQ(f["step"].integer(), 8);
  ASSERT_EQ(f["data"].bytes.size(), 16u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(float_at(f["data"].bytes, 4 * i), depth.data[i]) << i;
  const auto u = decode(ros2::kImage, encoded([&](cdr::CdrWriter& w) { ros2::depth_image(w, depth, 1.0, "K_optical", ros2::DepthEncoding::Uint16); }));
  EXPECT_EQ(u["encoding"].text(), "16UC1");
  EXPECT_EQ(u["step"].integer(), 4);
  const auto& d = u["data"].bytes;
  ASSERT_EQ(d.size(), 8u);
  const std::uint16_t expected[4] = {1500, 0, 0, 0};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(d[2 * i] | d[2 * i + 1] << 8, expected[i]) << i;
  EXPECT_EQ(ros2::depth_encoding("16UC1"), ros2::DepthEncoding::Uint16);
  EXPECT_THROW(ros2::depth_encoding("mono16"), std::invalid_argument);
}

TEST(Ros2Messages, CameraInfoCarriesThePinholeModel) {
  const Intrinsics in{500, 510, 319.5, 239.5, 640, 480};
  const auto v = decode(ros2::kCameraInfo, encoded([&](cdr::CdrWriter& w) { ros2::camera_info(w, in, 3.0, "K_optical"); }));
  EXPECT_EQ(v["width"].integer(), 640);
  EXPECT_EQ(v["height"].integer(), 480);
  EXPECT_EQ(v["distortion_model"].text(), "plumb_bob");
  ASSERT_EQ(v["d"].items.size(), 5u);
  const std::vector<double> k = {500, 0, 319.5, 0, 510, 239.5, 0, 0, 1};
  ASSERT_EQ(v["k"].items.size(), 9u);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(v["k"].items[i].number(), k[i]) << i;
  EXPECT_EQ(v["p"].items[0].number(), 500);
  EXPECT_EQ(v["p"].items[5].number(), 510);
  EXPECT_EQ(v["p"].items[10].number(), 1);
  EXPECT_EQ(v["roi"]["do_rectify"].integer(), 0);
}

TEST(Ros2Messages, PointCloud2HoldsTheFinitePointsWithPackedRgb) {
  PointCloud cloud;
  cloud.frame = "K";
  cloud.points = {{1, 2, 3}, {NAN, 0, 0}, {4, 5, 6}};
  cloud.colors = {{10, 20, 30}, {0, 0, 0}, {40, 50, 60}};  // BGR
  const auto v = decode(ros2::kPointCloud2, encoded([&](cdr::CdrWriter& w) { ros2::point_cloud2(w, cloud, 2.0); }));
  EXPECT_EQ(v["header"]["frame_id"].text(), "K");
  EXPECT_EQ(v["height"].integer(), 1);
  EXPECT_EQ(v["width"].integer(), 2);
  EXPECT_EQ(v["point_step"].integer(), 16);
  EXPECT_EQ(v["row_step"].integer(), 32);
  EXPECT_EQ(v["is_dense"].integer(), 1);
  ASSERT_EQ(v["fields"].items.size(), 4u);
  const char* names[4] = {"x", "y", "z", "rgb"};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(v["fields"].items[i]["name"].text(), names[i]);
    EXPECT_EQ(v["fields"].items[i]["offset"].integer(), 4 * i);
    EXPECT_EQ(v["fields"].items[i]["datatype"].integer(), 7);  // FLOAT32
    EXPECT_EQ(v["fields"].items[i]["count"].integer(), 1);
  }
  const auto& d = v["data"].bytes;
  ASSERT_EQ(d.size(), 32u);
  EXPECT_EQ(float_at(d, 16), 4.0f);
  EXPECT_EQ(float_at(d, 24), 6.0f);
  std::uint32_t rgb;
  std::memcpy(&rgb, d.data() + 28, 4);
  EXPECT_EQ(rgb, 0x003C3228u);  // r 60, g 50, b 40
  cloud.colors.clear();
  const auto plain = decode(ros2::kPointCloud2, encoded([&](cdr::CdrWriter& w) { ros2::point_cloud2(w, cloud, 2.0); }));
  EXPECT_EQ(plain["point_step"].integer(), 12);
  EXPECT_EQ(plain["fields"].items.size(), 3u);
}

TEST(Ros2Messages, TfMessageHoldsTheFrameTree) {
  RgbdFrame f;
  f.T_R_K = camera_mount(0.575, deg2rad(26));
  f.has_world_pose = true;
  f.T_W_R.translation() = Eigen::Vector3d(1, 2, 0);
  HeadPoses heads;
  HeadPose h;
  h.id = 4;
  h.T_K_H = pose_from_ypr({2.0, 0.1, 0.0}, kPi, 0.1, 0);
  heads.heads = {h};
  const auto v = decode(ros2::kTfMessage, encoded([&](cdr::CdrWriter& w) { ros2::tf_message(w, &f, &heads, 5.5); }));
  const auto& t = v["transforms"].items;
  ASSERT_EQ(t.size(), 4u);
  const std::pair<const char*, const char*> edges[4] = {{"R", "K"}, {"K", "K_optical"}, {"W", "R"}, {"K", "H4"}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(t[i]["header"]["frame_id"].text(), edges[i].first);
    EXPECT_EQ(t[i]["child_frame_id"].text(), edges[i].second);
    EXPECT_EQ(t[i]["header"]["stamp"]["nanosec"].integer(), 500000000);
  }
  const auto& tr = t[0]["transform"]["translation"];
  EXPECT_NEAR(tr["z"].number(), f.T_R_K.translation().z(), 1e-15);
  const auto& q = t[3]["transform"]["rotation"];
  const Eigen::Quaterniond back(q["w"].number(), q["x"].number(), q["y"].number(), q["z"].number());
  EXPECT_LT((back.toRotationMatrix() - h.T_K_H.linear()).norm(), 1e-12);
  EXPECT_EQ(t[2]["transform"]["translation"]["y"].number(), 2.0);
}

TEST(Ros2Messages, AReusedWriterGivesTheSameBytesAsAFreshOne) {
  ColorImage big(4, 4, 7), small(2, 1, 9);
  cdr::CdrWriter reused;
  ros2::image(reused, big, 1.0, "K_optical");
  ros2::image(reused, small, 2.0, "K_optical");  // shorter than what the buffer held
  EXPECT_EQ(reused.bytes(), encoded([&](cdr::CdrWriter& w) { ros2::image(w, small, 2.0, "K_optical"); }));
}

TEST(Ros2Messages, CloudStrideKeepsEveryNthPoint) {
  PointCloud cloud;
  for (int i = 0; i < 10; ++i) cloud.points.push_back({float(i), 0, 1});
  cloud.points[4].x() = NAN;  // skipped by the stride and by finiteness alike
  const auto v = decode(ros2::kPointCloud2, encoded([&](cdr::CdrWriter& w) { ros2::point_cloud2(w, cloud, 1.0, 3); }));
  ASSERT_EQ(v["width"].integer(), 4);  // points 0, 3, 6, 9
  EXPECT_EQ(float_at(v["data"].bytes, 12), 3.0f);
  EXPECT_EQ(float_at(v["data"].bytes, 36), 9.0f);
}
