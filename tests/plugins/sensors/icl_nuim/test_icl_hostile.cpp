// sensor.icl_nuim on the hostile inputs of issue 16 (items 3 and 7), made here from the
// ICL-NUIM frames in ../shared/data/icl-nuim-rgbd.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "perspecta/data_text.hpp"
#include "perspecta/errors.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/sensors/icl_nuim_player.hpp"
#include "perspecta/sensors/icl_nuim_reader.hpp"
#include "perspecta/testing/data.hpp"
#include "perspecta/testing/file_bytes.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace perspecta;
using namespace perspecta::sensors;
using perspecta::testing::expect_invalid;

fs::path copy_dataset(const fs::path& from, const std::string& name) {
  const fs::path d = perspecta::testing::fresh_test_dir("icl-hostile", name);
  fs::copy(from, d, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  for (const auto& e : fs::recursive_directory_iterator(d))
    fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add);
  return d;
}

}  // namespace

TEST(IclHostile, ColourJpegCutAnywhereIsRefusedByTheNode) {
  PERSPECTA_REQUIRE_DATA(data, "icl-nuim-rgbd");
  const fs::path d = copy_dataset(data, "cut-jpeg");
  const std::string jpg = perspecta::testing::read_bytes(data / "color" / "00000.jpg");
  for (int percent : {10, 25, 50, 75, 90, 99}) {
    perspecta::testing::write_bytes(d / "color" / "00000.jpg", jpg.substr(0, jpg.size() * std::size_t(percent) / 100));
    perspecta::testing::Harness h(std::make_unique<IclNuimPlayer>(), "icl");
    h.param("folder", d.string()).open();
    expect_invalid([&] { h.tick(); }, {(d / "color" / "00000.jpg").string(), "truncated JPEG"});
  }
}

TEST(IclHostile, InvalidUtf8InTheMatchFileNamesFileAndLine) {
  PERSPECTA_REQUIRE_DATA(data, "icl-nuim-rgbd");
  const fs::path d = copy_dataset(data, "utf8-match");
  std::string match = perspecta::testing::read_bytes(data / "rgbd.match");
  const std::size_t second_line = match.find('\n') + 1;
  match.insert(second_line + 6, "\xff\xfe");
  perspecta::testing::write_bytes(d / "rgbd.match", match);
  try {
    IclNuimReader r(d, IclNuimOptions{});
    FAIL() << "accepted";
  } catch (const InvalidInput& e) {
    const std::string msg = e.what();
    EXPECT_FALSE(invalid_utf8_at(msg)) << msg;
    EXPECT_NE(msg.find((d / "rgbd.match").string() + ":2: column 7: invalid UTF-8"), std::string::npos) << msg;
  }
  // The same in the trajectory.
  perspecta::testing::write_bytes(d / "rgbd.match", perspecta::testing::read_bytes(data / "rgbd.match"));
  perspecta::testing::write_bytes(d / "trajectory.log", "0 0 1\n\xc0\xaf 0 0 0\n");
  expect_invalid([&] { IclNuimReader r(d, IclNuimOptions{}); }, {"trajectory.log:2", "invalid UTF-8"});
}
