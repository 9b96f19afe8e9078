// Writes small ROS 2 bags for the player tests: colour, depth, CameraInfo and TF, in MCAP (with
// ros2msg schemas) or sqlite3 .db3 (without message definitions: the built-in ones serve).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace perspecta::testing {

struct TestBag {
  int frames = 3;
  int width = 4, height = 3;
  std::string depth_encoding = "16UC1";  // or 32FC1
  std::string rgb_encoding = "rgb8";     // or bgr8, mono8
  bool with_unknown_topic = true;        // a topic of a type the player does not use
  double rgb_offset_s = 0.005;           // colour stamp - depth stamp
};

// Depth of pixel (u, v) in frame i (metres); colour channel c of pixel (u, v) in frame i.
float test_depth(int i, int u, int v);
std::uint8_t test_colour(int i, int u, int v, int c);

void write_test_bag_mcap(const std::filesystem::path& file, const TestBag& bag);
void write_test_bag_db3(const std::filesystem::path& file, const TestBag& bag);

}  // namespace perspecta::testing
