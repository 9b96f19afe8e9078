// Acceptance 6: reading trees, and clear errors for truncated or malformed files.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <unistd.h>
#include <fstream>
#include <string>
#include <vector>

#include "perspecta/errors.hpp"
#include "perspecta/head_pose/forest_io.hpp"
#include "perspecta/testing/data.hpp"

using namespace perspecta;
using namespace perspecta::head_pose;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir() {
  static int n = 0;
  fs::path d = fs::temp_directory_path() / ("perspecta-forest-io-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
  fs::create_directories(d);
  return d;
}

std::vector<char> slurp(const fs::path& f) {
  std::ifstream in(f, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void spit(const fs::path& f, const std::vector<char>& d, std::size_t n = std::size_t(-1)) {
  std::ofstream out(f, std::ios::binary);
  out.write(d.data(), std::streamsize(std::min(n, d.size())));
}

template <class T>
void put(std::vector<char>& out, T v) {
  const char* p = reinterpret_cast<const char*>(&v);
  out.insert(out.end(), p, p + sizeof(T));
}

// A depth-1 release tree: root split, two leaves. `mutate` edits fields before writing.
std::vector<char> release_tree_bytes(int root_leaf_field = -1, int rect_x1 = 5, int n_leaves = 2) {
  std::vector<char> d;
  for (int v : {1, n_leaves, 80, 80, 1}) put<std::int32_t>(d, v);
  // node 0: split, node 1: leaf 0, node 2: leaf 1
  const int nodes[3][11] = {{root_leaf_field, rect_x1, 6, 40, 41, 10, 12, 8, 9, 0, -15},
                            {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
                            {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};
  for (const auto& n : nodes) {
    put<std::int32_t>(d, 0);
    put<std::int32_t>(d, 0);
    for (int v : n) put<std::int32_t>(d, v);
  }
  for (int l = 0; l < n_leaves; ++l) {
    put<std::int32_t>(d, l);
    for (float v : {1.0f, 10.f + l, 20.f, 30.f, -5.f, 6.f, 7.f, 100.f}) put<float>(d, v);
  }
  return d;
}

Forest small_forest() {
  Forest f;
  f.description = "test forest";
  Tree t;
  t.max_depth = 1;
  t.nodes.resize(3);
  t.nodes[0].left = 1;
  t.nodes[0].test = {1, 2, 3, 4, 50, 60, 7, 8, 12.5f};
  t.nodes[1].leaf = 0;
  t.nodes[2].leaf = 1;
  t.leaves.resize(2);
  t.leaves[0].p_head = 0.25f;
  t.leaves[1].p_head = 1.f;
  t.leaves[1].offset_mm = {1, 2, 3};
  t.leaves[1].angles_deg = {4, 5, 6};
  t.leaves[1].trace = 77.f;
  f.trees = {t, t};
  return f;
}

void expect_invalid(const std::function<void()>& fn, const std::string& must_contain) {
  try {
    fn();
    ADD_FAILURE() << "expected InvalidInput containing '" << must_contain << "'";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(must_contain), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(ReleaseTreeReader, ReadsASmallTree) {
  const fs::path f = temp_dir() / "tree000.bin";
  spit(f, release_tree_bytes());
  int pw = 0, ph = 0;
  const Tree t = read_release_tree(f, &pw, &ph);
  EXPECT_EQ(pw, 80);
  EXPECT_EQ(ph, 80);
  ASSERT_EQ(t.nodes.size(), 3u);
  ASSERT_FALSE(t.nodes[0].is_leaf());
  EXPECT_EQ(t.nodes[0].test.x1, 5);
  EXPECT_EQ(t.nodes[0].test.y1, 6);
  EXPECT_EQ(t.nodes[0].test.x2, 40);
  EXPECT_EQ(t.nodes[0].test.y2, 41);
  EXPECT_EQ(t.nodes[0].test.w1, 10);
  EXPECT_EQ(t.nodes[0].test.h1, 12);
  EXPECT_EQ(t.nodes[0].test.w2, 8);
  EXPECT_EQ(t.nodes[0].test.h2, 9);
  EXPECT_EQ(t.nodes[0].test.threshold, -15.f);
  EXPECT_EQ(t.nodes[t.nodes[0].left + 1].leaf, 1);
  ASSERT_EQ(t.leaves.size(), 2u);
  EXPECT_FLOAT_EQ(t.leaves[1].offset_mm.x(), 11.f);
  EXPECT_FLOAT_EQ(t.leaves[1].angles_deg.z(), 7.f);
  EXPECT_FLOAT_EQ(t.leaves[1].trace, 100.f);
}

TEST(ReleaseTreeReader, TruncatedFilesAreReportedWithTheFileName) {
  const std::vector<char> good = release_tree_bytes();
  const fs::path dir = temp_dir();
  for (std::size_t n : {std::size_t(0), std::size_t(3), std::size_t(20), std::size_t(70), good.size() - 1}) {
    const fs::path f = dir / ("cut" + std::to_string(n) + ".bin");
    spit(f, good, n);
    expect_invalid([&] { read_release_tree(f); }, "truncated");
    expect_invalid([&] { read_release_tree(f); }, f.string());
  }
}

TEST(ReleaseTreeReader, MalformedTreesAreRejected) {
  const fs::path dir = temp_dir();
  const fs::path bad_leaf = dir / "bad_leaf.bin";
  spit(bad_leaf, release_tree_bytes(/*root_leaf_field=*/7));
  expect_invalid([&] { read_release_tree(bad_leaf); }, "leaf 7");
  const fs::path bad_rect = dir / "bad_rect.bin";
  spit(bad_rect, release_tree_bytes(-1, /*rect_x1=*/75));
  expect_invalid([&] { read_release_tree(bad_rect); }, "outside the 80x80 patch");
  const fs::path extra = dir / "extra.bin";
  std::vector<char> d = release_tree_bytes();
  d.push_back(0);
  spit(extra, d);
  expect_invalid([&] { read_release_tree(extra); }, "unexpected bytes");
  const fs::path neg = dir / "neg.bin";
  spit(neg, release_tree_bytes(-1, 5, /*n_leaves=*/0));
  expect_invalid([&] { read_release_tree(neg); }, "number of leaves");
  expect_invalid([&] { read_release_forest(dir / "nowhere"); }, "no release trees");
  expect_invalid([&] { load_forest(dir / "missing.forest"); }, "does not exist");
}

TEST(ForestFile, RoundTrip) {
  const fs::path f = temp_dir() / "small.forest";
  const Forest a = small_forest();
  write_forest(a, f);
  const Forest b = load_forest(f);
  EXPECT_EQ(b.description, "test forest");
  ASSERT_EQ(b.trees.size(), 2u);
  EXPECT_EQ(b.trees[1].nodes[0].test.x2, 50);
  EXPECT_EQ(b.trees[1].nodes[0].test.threshold, 12.5f);
  EXPECT_EQ(b.trees[1].leaves[1].trace, 77.f);
  EXPECT_TRUE(b.trees[1].leaves[1].angles_deg.isApprox(Eigen::Vector3f(4, 5, 6)));
  EXPECT_EQ(load_forest(f, 1).trees.size(), 1u);
}

TEST(ForestFile, VersionTwoKeepsAngleSpreadsCalibrationAndEstimation) {
  const fs::path f = temp_dir() / "v2.forest";
  Forest a = small_forest();
  a.has_angle_spread = true;
  a.trees[1].leaves[1].angle_sd_deg = {3.5f, 7.25f, 1.5f};
  a.calibration = {true, -11.5, 2.5, 1.0, 1.25};
  a.estimation = {4.0, 30.0, 20.0};
  write_forest(a, f);
  EXPECT_EQ(slurp(f)[8], 2);   // version 2
  const Forest b = read_forest(f);
  EXPECT_TRUE(b.has_angle_spread);
  EXPECT_TRUE(b.trees[1].leaves[1].angle_sd_deg.isApprox(Eigen::Vector3f(3.5f, 7.25f, 1.5f)));
  EXPECT_TRUE(b.calibration.present);
  EXPECT_DOUBLE_EQ(b.calibration.pitch_offset_deg, -11.5);
  EXPECT_DOUBLE_EQ(b.calibration.pitch_gain, 2.5);
  EXPECT_DOUBLE_EQ(b.calibration.yaw_offset_deg, 1.0);
  EXPECT_DOUBLE_EQ(b.calibration.yaw_gain, 1.25);
  EXPECT_DOUBLE_EQ(b.estimation.weight_floor_deg, 4.0);
  EXPECT_DOUBLE_EQ(b.estimation.max_spread_deg, 30.0);
  EXPECT_DOUBLE_EQ(b.estimation.mode_radius_deg, 20.0);
  // Without spreads or calibration the flags say so.
  write_forest(small_forest(), f);
  const Forest c = read_forest(f);
  EXPECT_FALSE(c.has_angle_spread);
  EXPECT_FALSE(c.calibration.present);
}

TEST(ForestFile, VersionOneFilesAreStillRead) {
  const fs::path f = temp_dir() / "v1.forest";
  write_forest(small_forest(), f, 1);
  const std::vector<char> bytes = slurp(f);
  EXPECT_EQ(bytes[8], 1);
  const Forest b = read_forest(f);
  EXPECT_FALSE(b.has_angle_spread);
  EXPECT_FALSE(b.calibration.present);
  EXPECT_DOUBLE_EQ(b.estimation.mode_radius_deg, 0.0);
  EXPECT_EQ(b.trees[1].leaves[1].trace, 77.f);
  EXPECT_TRUE(b.trees[1].leaves[1].angles_deg.isApprox(Eigen::Vector3f(4, 5, 6)));
  EXPECT_TRUE(b.trees[1].leaves[1].angle_sd_deg.isZero());
  // Version 1 has no room for a calibration: the writer says so instead of dropping it.
  Forest calibrated = small_forest();
  calibrated.calibration.present = true;
  expect_invalid([&] { write_forest(calibrated, f, 1); }, "version 1 cannot hold");
  expect_invalid([&] { write_forest(small_forest(), f, 3); }, "version 3");
}

TEST(ForestFile, BadVersionTwoHeaderValuesAreNamed) {
  const fs::path dir = temp_dir();
  Forest a = small_forest();
  a.estimation.mode_radius_deg = 500;   // outside [0, 180]
  write_forest(a, dir / "radius.forest");
  expect_invalid([&] { read_forest(dir / "radius.forest"); }, "angle estimation setting 500");
  Forest n = small_forest();
  n.has_angle_spread = true;
  n.trees[0].leaves[0].angle_sd_deg = {-1, 0, 0};
  expect_invalid([&] { write_forest(n, dir / "negative.forest"); }, "negative angle spread");
}

TEST(ForestFile, TruncatedCorruptOrForeignFilesGiveClearErrors) {
  const fs::path dir = temp_dir();
  const fs::path f = dir / "small.forest";
  write_forest(small_forest(), f);
  const std::vector<char> good = slurp(f);
  for (std::size_t n : {std::size_t(0), std::size_t(5), std::size_t(12), std::size_t(40), good.size() / 2,
                        good.size() - 1}) {
    const fs::path cut = dir / ("cut" + std::to_string(n) + ".forest");
    spit(cut, good, n);
    try {
      read_forest(cut);
      ADD_FAILURE() << "truncated at " << n << " was accepted";
    } catch (const InvalidInput& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(cut.string()), std::string::npos) << msg;
      EXPECT_TRUE(msg.find("truncated") != std::string::npos || msg.find("magic") != std::string::npos) << msg;
    }
  }
  std::vector<char> flipped = good;
  flipped[good.size() / 2] ^= 0x40;
  spit(dir / "flipped.forest", flipped);
  expect_invalid([&] { read_forest(dir / "flipped.forest"); }, "checksum");
  std::vector<char> version = good;
  version[8] = 9;
  spit(dir / "version.forest", version);
  expect_invalid([&] { read_forest(dir / "version.forest"); }, "version 9");
  spit(dir / "text.forest", std::vector<char>{'h', 'e', 'l', 'l', 'o', '\n'});
  expect_invalid([&] { load_forest(dir / "text.forest"); }, "neither a perspecta forest");
}

TEST(ForestFile, WriterRefusesInvalidTrees) {
  Forest f = small_forest();
  f.trees[0].nodes[1].leaf = 5;
  expect_invalid([&] { write_forest(f, temp_dir() / "x.forest"); }, "leaf index 5");
  f = small_forest();
  f.trees[0].nodes[0].left = 0;   // a cycle
  expect_invalid([&] { write_forest(f, temp_dir() / "x.forest"); }, "child index");
}

TEST(ReleaseForest, ReadsTheReleaseTrees) {
  PERSPECTA_REQUIRE_DATA(dir, "fanelli-forest");
  const Forest f = load_forest(dir / "trees", 2);
  ASSERT_EQ(f.trees.size(), 2u);
  EXPECT_EQ(f.patch_width, 80);
  EXPECT_EQ(f.trees[0].max_depth, 15);
  EXPECT_EQ(f.trees[0].leaves.size(), 11329u);
  // A release tree cut short is reported, not read as garbage.
  const std::vector<char> d = slurp(dir / "trees" / "tree000.bin");
  const fs::path cut = temp_dir() / "tree000.bin";
  spit(cut, d, d.size() - 100);
  expect_invalid([&] { read_release_tree(cut); }, "truncated");
}
