// Streams a generated ROS 2 bag of about 1 GB (640x480 rgb8 + 16UC1 frames with CameraInfo and
// TF, uncompressed chunks) through sensor.rosbag2's reader and frame assembler, and prints the
// resident memory beyond one frame.   bench_bag_streaming [size_mb = 1024] [folder = /tmp]
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "perspecta/rosbag2/bag_reader.hpp"
#include "perspecta/sensors/rgbd_frame_assembler.hpp"
#include "test_bag_writer.hpp"

using namespace perspecta;

int main(int argc, char** argv) {
  const std::uint64_t size_mb = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 1024;
  const std::filesystem::path dir = argc > 2 ? argv[2] : std::filesystem::temp_directory_path();
  const auto file = dir / ("perspecta-bench-bag-" + std::to_string(::getpid()) + ".mcap");
  std::printf("writing %llu MB to %s ...\n", static_cast<unsigned long long>(size_mb), file.c_str());
  const int written = testing::write_large_bag_mcap(file, size_mb << 20);
  const double file_mb = double(std::filesystem::file_size(file)) / (1024.0 * 1024.0);

  const auto r = testing::stream_large_bag(file);
  std::printf("| bag (MB) | frames written | frames played | time (s) | MB/s | resident before (MB) | peak resident (MB) | beyond one frame (MB) |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::printf("| %.0f | %d | %d | %.1f | %.0f | %.1f | %.1f | %.1f |\n", file_mb, written, r.frames, r.seconds,
              file_mb / r.seconds, r.resident_before_mb, r.peak_resident_mb, r.beyond_one_frame_mb());
  std::filesystem::remove(file);
  return r.frames == written && r.beyond_one_frame_mb() <= 100.0 ? 0 : 1;
}
