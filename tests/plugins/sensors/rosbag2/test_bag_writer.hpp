// Writes small ROS 2 bags for the player tests: colour, depth, CameraInfo and TF, in MCAP (with
// ros2msg schemas) or sqlite3 .db3 (without message definitions: the built-in ones serve).
#pragma once

#include <cstdint>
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
// 640x480 rgb8 + 16UC1 frames at 30 Hz with CameraInfo and a static TF (base_link ->
// camera_optical), uncompressed chunks, until the file holds `bytes`; returns the frames.
int write_large_bag_mcap(const std::filesystem::path& file, std::uint64_t bytes);

// Plays such a bag through the bag reader and the frame assembler, one frame alive at a time
// (as a graph holds it), sampling the resident memory (/proc/self/statm) after every message.
struct StreamingResult {
  int frames = 0;
  double resident_before_mb = 0, peak_resident_mb = 0, seconds = 0;
  // Peak growth less one frame (640x480 BGR + float depth).
  double beyond_one_frame_mb() const;
};
StreamingResult stream_large_bag(const std::filesystem::path& file);

}  // namespace perspecta::testing
