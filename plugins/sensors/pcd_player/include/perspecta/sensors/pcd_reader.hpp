// Reading PCD files (PCL's point cloud format) into perspecta::PointCloud, and turning
// organized clouds into RGB-D frames. PCL is used for the data (ascii, binary and
// binary_compressed); the header is checked here first so that a bad file gets a
// message naming the file, the line and what was wrong.
//
// Frames: PCD points from a depth camera are in its optical frame (x right, y down,
// z forward); load_pcd_cloud converts them into the camera body frame K (x forward,
// y left, z up), which is what every perspecta message uses.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "perspecta/geometry.hpp"
#include "perspecta/messages/point_cloud.hpp"
#include "perspecta/messages/rgbd_frame.hpp"

namespace perspecta::sensors {

struct PcdField {
  std::string name;
  int size = 4;     // bytes per element
  char type = 'F';  // F float, U unsigned, I signed
  int count = 1;
};

struct PcdHeader {
  std::string version;
  std::vector<PcdField> fields;
  int width = 0, height = 0;
  std::size_t points = 0;
  std::vector<double> viewpoint;  // tx ty tz qw qx qy qz (read, not applied)
  std::string data;               // ascii, binary or binary_compressed
  std::size_t data_offset = 0;    // byte where the data starts
  int header_lines = 0;           // lines up to and including DATA
  std::size_t point_bytes() const;
  bool has_field(const std::string& name) const;
};

// Parses and checks the header, and that the data the header declares can be in the file
// (binary: long enough; binary_compressed: sizes LZF can produce; ascii: at least 2 bytes per
// value), so that nothing is allocated for points a file cannot hold.
// Throws InvalidInput naming the file, the header line and the problem.
PcdHeader read_pcd_header(const std::filesystem::path& file);
// Checks ascii data line by line: one line per point, exactly the header's number of values
// (FIELDS x COUNT) per line, each a number of its field's TYPE and SIZE (floats may be nan).
// Throws InvalidInput naming the file and the line.
void check_pcd_ascii_data(const std::filesystem::path& file, const PcdHeader& header);

// Loads a PCD file with fields x y z (and optionally rgb or rgba) into frame K.
// Organized clouds keep their width x height grid, invalid points as NaN.
PointCloud load_pcd_cloud(const std::filesystem::path& file);

// Lists the .pcd files of a folder sorted by name, or returns the one file given.
std::vector<std::filesystem::path> list_pcd_files(const std::filesystem::path& file_or_folder);

// Pinhole intrinsics of an organized cloud, by least squares on u = fx x/z + cx and
// v = fy y/z + cy over its valid points (optical coordinates, pixel (u, v) = grid index).
struct IntrinsicsFit {
  Intrinsics intrinsics;
  double rms_px = 0.0;     // residual of the fit
  std::size_t points = 0;  // valid points used
};
// Throws InvalidInput "<what>: ..." when the cloud is not organized or has too few valid points.
IntrinsicsFit estimate_intrinsics(const PointCloud& organized_K, const std::string& what = "estimate_intrinsics");

// Depth image (z of the optical frame, metres, 0 where invalid) and BGR colour of an
// organized cloud, with the given intrinsics. Throws InvalidInput if not organized.
RgbdFrame frame_from_organized_cloud(const PointCloud& organized_K, const Intrinsics& K);
// Projects any cloud through K into a K.width x K.height depth image (nearest point wins).
RgbdFrame frame_from_projection(const PointCloud& cloud_K, const Intrinsics& K);

}  // namespace perspecta::sensors
