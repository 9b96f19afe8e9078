// sensor.pcd_player: PCL's real clouds (when the data folder exists) and PCD files the test writes.
#include <gtest/gtest.h>
#include <unistd.h>  // getpid

#include <cstdlib>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>

#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sensors/pcd_player.hpp"
#include "perspecta/sensors/pcd_reader.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/conformance/sensor_driver.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sensors;

fs::path fresh_dir(const std::string& name) { return perspecta::testing::fresh_test_dir("pcd", name); }

using perspecta::testing::expect_invalid;

// An organized ascii PCD of a pinhole camera (fx, fy, cx, cy) looking at a slanted plane,
// with packed rgb and one NaN point.
const Intrinsics kTrue{300.0, 310.0, 15.5, 11.0, 32, 24};

fs::path write_organized_ascii(const fs::path& dir, const std::string& name) {
  const fs::path f = dir / name;
  std::ofstream out(f);
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\n"
         "TYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 32\nHEIGHT 24\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 768\nDATA ascii\n";
  out.precision(9);
  for (int v = 0; v < kTrue.height; ++v)
    for (int u = 0; u < kTrue.width; ++u) {
      const std::uint32_t packed = (std::uint32_t(u * 8) << 16) | (std::uint32_t(v * 10) << 8) | 7u;  // R G B
      float rgb;
      std::memcpy(&rgb, &packed, sizeof(rgb));
      if (u == 3 && v == 4) {
        out << "nan nan nan " << rgb << "\n";
        continue;
      }
      const double z = 1.0 + 0.02 * u + 0.01 * v;
      const Eigen::Vector3d p = kTrue.unproject_optical(u, v, z);
      out << p.x() << " " << p.y() << " " << p.z() << " " << rgb << "\n";
    }
  return f;
}

fs::path write_text(const fs::path& f, const std::string& s) {
  std::ofstream(f) << s;
  return f;
}

// ---- files written by the test ----

TEST(PcdReader, LoadsAnOrganizedCloudIntoTheBodyFrame) {
  const fs::path f = write_organized_ascii(fresh_dir("organized"), "a.pcd");
  const PointCloud c = load_pcd_cloud(f);
  EXPECT_EQ(c.frame, "K");
  EXPECT_EQ(c.width, 32);
  EXPECT_EQ(c.height, 24);
  ASSERT_TRUE(c.has_colors());
  EXPECT_FALSE(c.points[4 * 32 + 3].allFinite());
  // Pixel (10, 5): optical (x, y, z) -> body (z, -x, -y).
  const double z = 1.0 + 0.2 + 0.05;
  const Eigen::Vector3d opt = kTrue.unproject_optical(10, 5, z);
  EXPECT_LT((c.points[5 * 32 + 10].cast<double>() - optical_to_body(opt)).norm(), 1e-6);
  EXPECT_EQ(c.colors[5 * 32 + 10][0], 7);   // B
  EXPECT_EQ(c.colors[5 * 32 + 10][1], 50);  // G
  EXPECT_EQ(c.colors[5 * 32 + 10][2], 80);  // R
}

TEST(PcdReader, FitsTheIntrinsicsOfAnOrganizedCloud) {
  const PointCloud c = load_pcd_cloud(write_organized_ascii(fresh_dir("fit"), "a.pcd"));
  const IntrinsicsFit fit = estimate_intrinsics(c);
  EXPECT_NEAR(fit.intrinsics.fx, kTrue.fx, 1e-3);
  EXPECT_NEAR(fit.intrinsics.fy, kTrue.fy, 1e-3);
  EXPECT_NEAR(fit.intrinsics.cx, kTrue.cx, 1e-3);
  EXPECT_NEAR(fit.intrinsics.cy, kTrue.cy, 1e-3);
  EXPECT_EQ(fit.points, 767u);
  EXPECT_LT(fit.rms_px, 1e-3);
}

TEST(PcdReader, OrganizedCloudBecomesDepthAndColour) {
  const PointCloud c = load_pcd_cloud(write_organized_ascii(fresh_dir("frame"), "a.pcd"));
  const RgbdFrame f = frame_from_organized_cloud(c, kTrue);
  EXPECT_FLOAT_EQ(f.depth.at(10, 5), 1.25f);
  EXPECT_EQ(f.depth.at(3, 4), 0.0f);  // NaN point -> invalid depth
  EXPECT_EQ(f.rgb.at(10, 5, 2), 80);
  // Back-projecting the frame gives the cloud's points again.
  const PointCloud back = cloud_from_frame(f, 1, true);
  ASSERT_EQ(back.points.size(), c.points.size());
  for (std::size_t i = 0; i < c.points.size(); ++i) {
    if (!c.points[i].allFinite()) continue;
    EXPECT_LT((back.points[i] - c.points[i]).norm(), 1e-5f) << i;
  }
}

TEST(PcdReader, ProjectsAnUnorganizedCloudNearestPointFirst) {
  PointCloud c;
  c.points = {optical_to_body(Eigen::Vector3d(0, 0, 2.0)).cast<float>(),
              optical_to_body(Eigen::Vector3d(0, 0, 1.0)).cast<float>(),  // same pixel, nearer
              optical_to_body(Eigen::Vector3d(0.5, 0.25, 1.0)).cast<float>(),
              optical_to_body(Eigen::Vector3d(0, 0, -1.0)).cast<float>()};  // behind the camera
  c.width = 4;
  const Intrinsics K{10, 10, 5, 5, 11, 11};
  const RgbdFrame f = frame_from_projection(c, K);
  EXPECT_FLOAT_EQ(f.depth.at(5, 5), 1.0f);
  EXPECT_FLOAT_EQ(f.depth.at(10, 8), 1.0f);  // u = 10 * 0.5 + 5 = 10, v = 10 * 0.25 + 5 = 7.5 -> 8
  int valid = 0;
  for (float z : f.depth.data) valid += z > 0;
  EXPECT_EQ(valid, 2);
}

TEST(PcdPlayerNode, PlaysAFolderInNameOrder) {
  const fs::path d = fresh_dir("folder");
  write_organized_ascii(d, "b.pcd");
  write_organized_ascii(d, "a.pcd");
  write_text(d / "notes.txt", "not a cloud");
  perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
  h.param("path", d.string()).param("mount_height_m", ParamValue(0.5)).open();
  ASSERT_TRUE(h.tick());
  auto f = h.output<RgbdFrame>("frame");
  auto c = h.output<PointCloud>("cloud");
  ASSERT_TRUE(f && c);
  EXPECT_EQ(f->source, (d / "a.pcd").string());
  EXPECT_NEAR(f->intrinsics.fx, kTrue.fx, 1e-3);
  EXPECT_NEAR(f->T_R_K.translation().z(), 0.5, 1e-12);
  EXPECT_EQ(c->size(), 767u);
  ASSERT_TRUE(h.tick());
  EXPECT_EQ(h.output<RgbdFrame>("frame")->source, (d / "b.pcd").string());
  EXPECT_DOUBLE_EQ(h.output<RgbdFrame>("frame")->stamp, 1.0 / 30.0);
  EXPECT_FALSE(h.tick());
}

TEST(PcdPlayerNode, UnorganizedCloudIsRefusedUnlessProjected) {
  const fs::path d = fresh_dir("unorganized");
  const fs::path f = write_text(d / "u.pcd",
                                "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                                "POINTS 2\nDATA ascii\n0 0 1\n0.1 0 2\n");
  {
    perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
    h.param("path", f.string()).open();
    expect_invalid([&] { h.tick(); }, {f.string(), "unorganized", "project_unorganized"});
  }
  {
    perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
    h.param("path", f.string()).param("project_unorganized", ParamValue(true));
    expect_invalid([&] { h.open(); }, {"intrinsics"});
  }
  perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
  h.param("path", f.string())
      .param("project_unorganized", ParamValue(true))
      .param("intrinsics", std::vector<double>{100, 100, 9.5, 7.5})
      .param("image_size", std::vector<double>{20, 16})
      .open();
  ASSERT_TRUE(h.tick());
  auto frame = h.output<RgbdFrame>("frame");
  EXPECT_EQ(frame->depth.width, 20);
  EXPECT_EQ(h.output<PointCloud>("cloud")->size(), 2u);
}

TEST(PcdPlayerNode, NotAPinholeCloudNeedsIntrinsics) {
  // An organized cloud whose points do not follow one pinhole model (a random-ish grid).
  const fs::path d = fresh_dir("not-pinhole");
  std::ofstream out(d / "w.pcd");
  out << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 8\nHEIGHT 8\nPOINTS 64\nDATA ascii\n";
  for (int i = 0; i < 64; ++i) out << std::sin(i * 1.7) << " " << std::cos(i * 2.3) << " " << 2.0 + std::sin(i) << "\n";
  out.close();
  perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
  h.param("path", (d / "w.pcd").string()).open();
  expect_invalid([&] { h.tick(); }, {"w.pcd", "not a pinhole image", "intrinsics"});
}

// ---- bad files ----

TEST(PcdReaderErrors, GarbageHeader) {
  const fs::path d = fresh_dir("garbage");
  const fs::path f = write_text(d / "g.pcd", "this is not a point cloud\nat all\n");
  expect_invalid([&] { load_pcd_cloud(f); }, {"g.pcd:1", "unknown header keyword 'this'"});
  std::string binary(200, '\0');
  for (std::size_t i = 0; i < binary.size(); ++i) binary[i] = char(i * 37 + 1);
  const fs::path b = write_text(d / "b.pcd", binary);
  expect_invalid([&] { load_pcd_cloud(b); }, {"b.pcd:1", "not text"});
  const fs::path e = write_text(d / "e.pcd", "");
  expect_invalid([&] { load_pcd_cloud(e); }, {"e.pcd", "0 bytes"});
}

TEST(PcdReaderErrors, InconsistentHeaders) {
  const fs::path d = fresh_dir("inconsistent");
  auto header = [](const std::string& fields, const std::string& size, const std::string& points) {
    return "VERSION 0.7\nFIELDS " + fields + "\nSIZE " + size +
           "\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS " + points + "\nDATA ascii\n0 0 1\n0 0 1\n";
  };
  expect_invalid([&] { load_pcd_cloud(write_text(d / "a.pcd", header("x y z", "4 4", "2"))); },
                 {"a.pcd", "3 FIELDS but 2 SIZE"});
  expect_invalid([&] { load_pcd_cloud(write_text(d / "b.pcd", header("x y z", "4 4 4", "5"))); },
                 {"b.pcd", "POINTS 5 is not WIDTH x HEIGHT"});
  expect_invalid([&] { load_pcd_cloud(write_text(d / "c.pcd", header("x y w", "4 4 4", "2"))); },
                 {"c.pcd", "no field 'z'"});
  expect_invalid([&] { load_pcd_cloud(write_text(d / "d.pcd", "VERSION 0.7\nFIELDS x y z\n")); },
                 {"d.pcd", "before its DATA line"});
  expect_invalid([&] { load_pcd_cloud(write_text(d / "e.pcd", "VERSION 0.7\nWIDTH two\n")); },
                 {"e.pcd:2", "WIDTH 'two'"});
}

TEST(PcdReaderErrors, TruncatedAsciiData) {
  const fs::path d = fresh_dir("truncated-ascii");
  const fs::path f = write_text(d / "t.pcd",
                                "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
                                "POINTS 4\nDATA ascii\n0 0 1\n0 0 1\n");
  expect_invalid([&] { load_pcd_cloud(f); }, {"t.pcd", "truncated"});
}

TEST(PcdReaderErrors, MissingPathAndEmptyFolder) {
  const fs::path d = fresh_dir("empty-folder");
  expect_invalid([&] { list_pcd_files(d); }, {d.string(), "no .pcd files"});
  expect_invalid([&] { list_pcd_files(d / "nothing"); }, {"nothing", "no such file or folder"});
  expect_invalid([&] { load_pcd_cloud(d / "nothing.pcd"); }, {"nothing.pcd", "no such file"});
}

// ---- PCL's real clouds ----

fs::path copy_writable(const fs::path& from, const fs::path& to) {
  fs::copy_file(from, to, fs::copy_options::overwrite_existing);
  fs::permissions(to, fs::perms::owner_read | fs::perms::owner_write, fs::perm_options::replace);
  return to;
}

TEST(PcdRealData, FivePeopleIsAnOrganizedKinectCloud) {
  PERSPECTA_REQUIRE_DATA(data, "pcl-clouds");
  const PointCloud c = load_pcd_cloud(data / "five_people.pcd");
  EXPECT_EQ(c.width, 640);
  EXPECT_EQ(c.height, 480);
  ASSERT_TRUE(c.has_colors());
  std::size_t finite = 0;
  double min_x = 1e9, max_x = 0;
  for (const auto& p : c.points)
    if (p.allFinite()) {
      ++finite;
      min_x = std::min(min_x, double(p.x()));
      max_x = std::max(max_x, double(p.x()));
    }
  EXPECT_GT(finite, 100000u);
  EXPECT_GT(min_x, 0.3);  // everything is in front of the camera (x forward in K)
  EXPECT_LT(max_x, 12.0);
  const IntrinsicsFit fit = estimate_intrinsics(c);
  EXPECT_NEAR(fit.intrinsics.fx, 525.0, 0.01);  // PCL's OpenNI grabber default for a Kinect
  EXPECT_NEAR(fit.intrinsics.fy, 525.0, 0.01);
  EXPECT_NEAR(fit.intrinsics.cx, 319.5, 0.01);
  EXPECT_NEAR(fit.intrinsics.cy, 239.5, 0.01);
  EXPECT_LT(fit.rms_px, 0.01);
}

TEST(PcdRealData, EveryOrganizedCloudPlays) {
  PERSPECTA_REQUIRE_DATA(data, "pcl-clouds");
  for (const char* name :
       {"five_people.pcd", "milk_cartoon_all_small_clorox.pcd", "table_scene_mug_stereo_textured.pcd"}) {
    perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
    h.param("path", (data / name).string()).param("cloud_stride", 4).open();
    ASSERT_TRUE(h.tick()) << name;
    auto f = h.output<RgbdFrame>("frame");
    auto cloud = h.output<PointCloud>("cloud");
    EXPECT_EQ(f->depth.width, 640) << name;
    EXPECT_EQ(f->rgb.width, 640) << name;
    EXPECT_GT(cloud->size(), 5000u) << name;
    EXPECT_FALSE(h.tick()) << name;
  }
  // The three grabber frames as one sequence.
  perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
  h.param("path", (data / "grabber_sequences" / "pcd").string()).param("cloud_stride", 8).open();
  int n = 0;
  while (h.tick()) ++n;
  EXPECT_EQ(n, 3);
}

TEST(PcdRealData, FrameReproducesTheCloud) {
  PERSPECTA_REQUIRE_DATA(data, "pcl-clouds");
  const PointCloud c = load_pcd_cloud(data / "five_people.pcd");
  const IntrinsicsFit fit = estimate_intrinsics(c);
  const PointCloud back = cloud_from_frame(frame_from_organized_cloud(c, fit.intrinsics), 1, true);
  ASSERT_EQ(back.points.size(), c.points.size());
  double worst = 0;
  for (std::size_t i = 0; i < c.points.size(); i += 7)
    if (c.points[i].allFinite()) worst = std::max(worst, double((back.points[i] - c.points[i]).norm()));
  EXPECT_LT(worst, 0.01);  // metres, at up to ~10 m range
}

TEST(PcdRealData, UnorganizedPlaneIsRefusedWithAClearMessage) {
  PERSPECTA_REQUIRE_DATA(data, "pcl-clouds");
  const PointCloud c = load_pcd_cloud(data / "sac_plane_test.pcd");  // ascii, x y z + normals
  EXPECT_FALSE(c.organized());
  EXPECT_EQ(c.size(), 3283u);
  EXPECT_FALSE(c.has_colors());
  perspecta::testing::Harness h(std::make_unique<PcdPlayer>(), "pcd");
  h.param("path", (data / "sac_plane_test.pcd").string()).open();
  expect_invalid([&] { h.tick(); }, {"sac_plane_test.pcd", "unorganized"});
}

TEST(PcdRealDataErrors, TruncatedCompressedCopy) {
  PERSPECTA_REQUIRE_DATA(data, "pcl-clouds");
  const fs::path d = fresh_dir("truncated-real");
  const fs::path f = copy_writable(data / "five_people.pcd", d / "five_people.pcd");
  fs::resize_file(f, fs::file_size(f) / 2);
  expect_invalid([&] { load_pcd_cloud(f); }, {f.string(), "truncated"});
  // Header only.
  const fs::path g = copy_writable(data / "five_people.pcd", d / "header_only.pcd");
  fs::resize_file(g, 200);
  expect_invalid([&] { load_pcd_cloud(g); }, {g.string()});
}

TEST(PcdRealDataErrors, CorruptCompressedPayload) {
  PERSPECTA_REQUIRE_DATA(data, "pcl-clouds");
  const fs::path d = fresh_dir("corrupt-real");
  const fs::path f = copy_writable(data / "five_people.pcd", d / "five_people.pcd");
  const PcdHeader h = read_pcd_header(f);
  {
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(std::streamoff(h.data_offset + 8 + 1000));
    const std::string junk(4000, '\x7f');
    io.write(junk.data(), std::streamsize(junk.size()));
  }
  // LZF either refuses the payload or decodes garbage of the right size; never a crash.
  try {
    const PointCloud c = load_pcd_cloud(f);
    EXPECT_EQ(c.size(), 640u * 480u);
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(f.string()), std::string::npos) << e.what();
  }
  // A garbage header on a copy of the real file.
  const fs::path g = copy_writable(data / "five_people.pcd", d / "garbage_header.pcd");
  {
    std::fstream io(g, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(50);
    io.write("\x01\x02GARBAGE\x03", 10);
  }
  expect_invalid([&] { load_pcd_cloud(g); }, {g.string()});
}

fs::path conformance_folder() {
  const fs::path d = fresh_dir("conformance");
  write_organized_ascii(d, "a.pcd");
  write_organized_ascii(d, "b.pcd");
  return d;
}

}  // namespace

PERSPECTA_SENSOR_DRIVER_CONFORMANCE(
    PcdPlayer, [] { return std::make_unique<PcdPlayer>(); },
    (perspecta::testing::SensorParams{{"path", conformance_folder().string()}}), 2)
