#include "perspecta/sinks/pcd_writer.hpp"

#include <cstdio>
#include <limits>

#include <pcl/io/pcd_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "perspecta/errors.hpp"
#include "perspecta/geometry.hpp"

namespace perspecta::sinks {
namespace fs = std::filesystem;

namespace {

Eigen::Vector3f convert(const Eigen::Vector3f& p, PcdCoordinates c) {
  if (c == PcdCoordinates::body || !p.allFinite()) return p;
  return body_to_optical(p.cast<double>()).cast<float>();
}

template <class PointT>
void fill_geometry(pcl::PointCloud<PointT>& out, const PointCloud& in, PcdCoordinates c) {
  const bool organized = in.organized() && std::size_t(in.width) * std::size_t(in.height) == in.points.size();
  out.width = organized ? std::uint32_t(in.width) : std::uint32_t(in.points.size());
  out.height = organized ? std::uint32_t(in.height) : 1u;
  out.points.resize(in.points.size());
  bool dense = true;
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    const Eigen::Vector3f p = convert(in.points[i], c);
    out.points[i].x = p.x();
    out.points[i].y = p.y();
    out.points[i].z = p.z();
    dense = dense && p.allFinite();
  }
  out.is_dense = dense;
}

template <class PointT>
void save(const fs::path& file, const pcl::PointCloud<PointT>& cloud, bool compressed) {
  int rc = -1;
  try {
    rc = compressed ? pcl::io::savePCDFileBinaryCompressed(file.string(), cloud)
                    : pcl::io::savePCDFileBinary(file.string(), cloud);
  } catch (const std::exception& e) {
    throw InvalidInput(file.string() + ": cannot write the PCD file: " + e.what());
  }
  if (rc != 0) throw InvalidInput(file.string() + ": cannot write the PCD file (PCL error " + std::to_string(rc) + ")");
}

}  // namespace

void write_pcd(const fs::path& file, const PointCloud& cloud, bool compressed, PcdCoordinates c) {
  if (cloud.points.empty()) {
    // PCL refuses to write an empty cloud; an empty file would not be a PCD. Write the header.
    std::FILE* f = std::fopen(file.string().c_str(), "wb");
    if (!f) throw InvalidInput(file.string() + ": cannot write the PCD file");
    std::fputs(
        "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
        "WIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n",
        f);
    std::fclose(f);
    return;
  }
  if (cloud.has_colors()) {
    pcl::PointCloud<pcl::PointXYZRGB> out;
    fill_geometry(out, cloud, c);
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      out.points[i].b = cloud.colors[i][0];
      out.points[i].g = cloud.colors[i][1];
      out.points[i].r = cloud.colors[i][2];
    }
    save(file, out, compressed);
  } else {
    pcl::PointCloud<pcl::PointXYZ> out;
    fill_geometry(out, cloud, c);
    save(file, out, compressed);
  }
}

void PcdSink::setup(Spec& s) {
  s.describe(
      "Writes point clouds as PCD files, one per input port and tick: <port>_<tick>.pcd (tick with 6 digits), "
      "binary (or binary_compressed), fields x y z (+ rgb), organized grids kept. Points stay in the message's "
      "frame (body axes: x forward, y left, z up) unless coordinates: optical.");
  s.optional_input<PointCloud>("cloud", "a cloud, e.g. a sensor's camera cloud (frame K)");
  s.optional_input<PointCloud>("map", "a second cloud, e.g. the accumulated map");
  s.optional_input<PointCloud>("view", "a third cloud, e.g. a person's mentally rotated view");
  declare_output_folder(s);
  s.param(compressed_, "compressed", "write binary_compressed instead of binary", false);
  s.param(coordinates_, "coordinates",
          "body: as in the message; optical: camera optical axes (x right, y down, z forward)", "body")
      .choices({"body", "optical"});
}

void PcdSink::open(Context& c) {
  folder_ = output_folder(c);
}

void PcdSink::process(Context& c) {
  for (const auto& slot : c.inputs()) {
    auto cloud = c.get_if<PointCloud>(slot.name);
    if (!cloud) continue;
    char name[96];
    std::snprintf(name, sizeof(name), "%s_%06lld.pcd", slot.name.c_str(), static_cast<long long>(c.tick()));
    write_pcd(folder_ / name, *cloud, compressed_,
              coordinates_ == "optical" ? PcdCoordinates::optical : PcdCoordinates::body);
  }
}

}  // namespace perspecta::sinks
