// sensor.biwi on the hostile inputs of issue 16 (item 6 and the data-file part of item 3),
// each made here from the released frames in ../shared/data/fanelli-forest/biwi-frames.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <regex>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sensors/biwi_player.hpp"
#include "perspecta/sensors/biwi_reader.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/file_bytes.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sensors;
using perspecta::testing::expect_invalid;


// A copy of the released depth frames, optionally without their pose files.
fs::path copy_frames(const fs::path& released, const std::string& name, bool poses) {
  const fs::path d = perspecta::testing::fresh_test_dir("biwi-hostile", name);
  for (const auto& e : fs::directory_iterator(released)) {
    const std::string f = e.path().filename().string();
    if (f.find("_depth.bin") != std::string::npos || (poses && f.find("_pose.bin") != std::string::npos))
      perspecta::testing::write_bytes(d / f, perspecta::testing::read_bytes(e.path()));
  }
  return d;
}

}  // namespace

TEST(BiwiHostile, HugeFrameNumberIsRefusedNamingTheFile) {
  PERSPECTA_REQUIRE_DATA(data, "fanelli-forest");
  const fs::path d = copy_frames(data / "biwi-frames", "huge-number", true);
  fs::rename(d / "frame_00100_depth.bin", d / "frame_99999999999_depth.bin");
  expect_invalid([&] { list_biwi_frames(d); }, {(d / "frame_99999999999_depth.bin").string(), "out of range"});
  perspecta::testing::Harness h(std::make_unique<BiwiPlayer>(), "biwi");
  h.param("path", (d / "frame_99999999999_depth.bin").string());
  expect_invalid([&] { h.open(); }, {"frame_99999999999_depth.bin", "out of range"});
}

TEST(BiwiHostile, FolderWithoutPoseFilesPlaysWithoutTruth) {
  PERSPECTA_REQUIRE_DATA(data, "fanelli-forest");
  const fs::path d = copy_frames(data / "biwi-frames", "no-poses", false);
  const auto frames = list_biwi_frames(d);
  ASSERT_EQ(frames.size(), 3u);
  for (const auto& f : frames) EXPECT_FALSE(f.pose) << f.depth;
  perspecta::testing::Harness h(std::make_unique<BiwiPlayer>(), "biwi");
  h.param("path", d.string()).open();
  int played = 0;
  while (h.tick()) {
    ASSERT_NE(h.output<RgbdFrame>("frame"), nullptr);
    EXPECT_EQ(h.output<HeadPoses>("truth"), nullptr);
    ++played;
  }
  EXPECT_EQ(played, 3);
}

TEST(BiwiHostile, CalibrationWithNanInfOrZeroIntrinsicsIsRefused) {
  PERSPECTA_REQUIRE_DATA(data, "fanelli-forest");
  const std::string cal = perspecta::testing::read_bytes(data / "biwi-frames" / "depth.cal");
  ASSERT_NO_THROW(read_biwi_calibration(data / "biwi-frames" / "depth.cal"));
  const fs::path d = perspecta::testing::fresh_test_dir("biwi-hostile", "cal");
  // Each of fx, cx, fy, cy (the 1st, 3rd, 5th and 6th numbers) replaced by each bad value.
  const std::vector<std::string> numbers = [&] {
    std::vector<std::string> v;
    std::istringstream ss(cal);
    for (std::string t; ss >> t;) v.push_back(t);
    return v;
  }();
  ASSERT_EQ(numbers.size(), 27u);
  int refused = 0;
  for (std::size_t which : {0u, 2u, 4u, 5u, 25u, 26u})
    for (const char* bad : {"nan", "inf", "-inf", "0", "1e308", "-320"}) {
      std::vector<std::string> v = numbers;
      v[which] = bad;
      std::string text;
      for (const auto& t : v) text += t + " ";
      const fs::path f = d / ("depth_" + std::to_string(which) + "_" + bad + ".cal");
      perspecta::testing::write_bytes(f, text);
      // cx = 0 or cy = 0 is a legal (if odd) principal point on the image border.
      if ((which == 2 || which == 5) && std::string(bad) == "0") {
        EXPECT_NO_THROW(read_biwi_calibration(f));
        continue;
      }
      expect_invalid([&] { read_biwi_calibration(f); }, {f.string()});
      ++refused;
    }
  EXPECT_EQ(refused, 34);
}

TEST(BiwiHostile, InvalidUtf8InCalibrationGivesAValidUtf8Message) {
  PERSPECTA_REQUIRE_DATA(data, "fanelli-forest");
  std::string cal = perspecta::testing::read_bytes(data / "biwi-frames" / "depth.cal");
  cal.replace(0, 3, "\xff\xfe\x80");
  const fs::path d = perspecta::testing::fresh_test_dir("biwi-hostile", "utf8");
  perspecta::testing::write_bytes(d / "depth.cal", cal);
  try {
    read_biwi_calibration(d / "depth.cal");
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    const std::string msg = e.what();
    EXPECT_FALSE(invalid_utf8_at(msg)) << msg;
    EXPECT_NE(msg.find("\\xFF\\xFE\\x80"), std::string::npos) << msg;
    EXPECT_NE(msg.find((d / "depth.cal").string()), std::string::npos) << msg;
  }
}
