// Conformance suite for the sink role (roles/sink.hpp), for sinks that write files. Any such
// Sink runs it by instantiating the value-parameterised suite once, in exactly one source
// file of its test executable, with a function that pushes the inputs of tick t:
//
//   #include "perspecta/testing/conformance/sink.hpp"
//   using perspecta::testing::conformance::SinkCase;
//   using perspecta::testing::conformance::SinkConformance;
//   INSTANTIATE_TEST_SUITE_P(Mine, SinkConformance,
//       ::testing::Values(SinkCase{"mine", [] { return std::make_unique<MySink>(); },
//                                  [](perspecta::testing::Harness& h, int t) { h.push("cloud", ...); },
//                                  perspecta::testing::conformance::SinkOutput::folder}),
//       perspecta::testing::conformance::sink_case_name);
//
// The checks: `path` is declared, a string that names an output path, empty by default; with
// `path` set the sink writes there and nothing into its run folder; without it, into its run
// folder; at the end of the stream (finish) every file is complete: close() changes no byte;
// a `path` that cannot be created is an InvalidInput at open naming it; two runs of the same
// messages write the same bytes (unless the case says the format stamps the time).
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "perspecta/errors.hpp"
#include "perspecta/roles/sink.hpp"
#include "perspecta/testing/harness.hpp"
#include "perspecta/testing/temp_dir.hpp"

namespace perspecta::testing::conformance {

enum class SinkOutput { folder, file };

struct SinkCase {
  std::string name;                                   // test name suffix (letters, digits, _)
  std::function<std::unique_ptr<Sink>()> make;
  std::function<void(Harness&, int)> feed;            // pushes the inputs of tick t
  SinkOutput output = SinkOutput::folder;             // what `path` names
  std::map<std::string, ParamValue> params = {};      // parameters of every run
  int ticks = 2;                                      // ticks fed before the end of the stream
  bool deterministic = true;                          // the same messages give the same bytes
};

inline std::string sink_case_name(const ::testing::TestParamInfo<SinkCase>& info) { return info.param.name; }

// Every regular file under `root` (relative path -> bytes).
inline std::map<std::string, std::string> files_under(const std::filesystem::path& root) {
  std::map<std::string, std::string> out;
  std::error_code ec;
  if (!std::filesystem::exists(root, ec)) return out;
  for (auto it = std::filesystem::recursive_directory_iterator(root, ec);
       it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    if (!it->is_regular_file()) continue;
    std::ifstream f(it->path(), std::ios::binary);
    out[std::filesystem::relative(it->path(), root).generic_string()] =
        std::string(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  }
  return out;
}

class SinkConformance : public ::testing::TestWithParam<SinkCase> {
 protected:
  static constexpr const char* kNode = "sink_under_test";
  std::unique_ptr<Harness> make_sink(const std::filesystem::path& run_dir, const std::string& path) const {
    auto h = std::make_unique<Harness>(GetParam().make(), kNode);
    for (const auto& [k, v] : GetParam().params) h->param(k, v);
    if (!path.empty()) h->param(Sink::kPathParam, path);
    h->output_dir(run_dir);
    return h;
  }
  void feed_all(Harness& h) const {
    h.open();
    for (int t = 0; t < GetParam().ticks; ++t) {
      GetParam().feed(h, t);
      h.tick();
    }
  }
  // The path a run writes to, inside `dir`.
  std::filesystem::path target_in(const std::filesystem::path& dir) const {
    return GetParam().output == SinkOutput::file ? dir / "out" / "written.out" : dir / "out";
  }
  std::map<std::string, std::string> written(const std::filesystem::path& target) const {
    if (GetParam().output == SinkOutput::folder) return files_under(target);
    std::map<std::string, std::string> one;
    std::ifstream f(target, std::ios::binary);
    if (f) one[target.filename().string()] = std::string(std::istreambuf_iterator<char>(f), {});
    return one;
  }
};

TEST_P(SinkConformance, DeclaresThePath) {
  auto node = GetParam().make();
  ASSERT_TRUE(node);
  Spec spec;
  node->setup(spec);
  const ParamSpec* path = spec.find_param(Sink::kPathParam);
  ASSERT_NE(path, nullptr) << "a file sink declares `path`";
  EXPECT_EQ(path->type(), ::perspecta::ParamType::string);
  EXPECT_EQ(path->path_kind(), PathKind::output_path);
  ASSERT_TRUE(path->default_value().has_value());
  EXPECT_EQ(std::get<std::string>(*path->default_value()), "") << "empty = the node's run folder";
}

TEST_P(SinkConformance, WritesUnderPathAndNothingInTheRunFolder) {
  const std::filesystem::path dir = fresh_test_dir("sink", GetParam().name + "-WritesUnderPathAndNothingInTheRunFolder");
  auto h = make_sink(dir / "run", target_in(dir).string());
  feed_all(*h);
  h->finish();
  const auto files = written(target_in(dir));
  EXPECT_FALSE(files.empty()) << "nothing written to " << target_in(dir);
  for (const auto& [name, bytes] : files) EXPECT_FALSE(bytes.empty()) << name << " is empty";
  EXPECT_TRUE(files_under(dir / "run").empty()) << "files written into the run folder although `path` is set";
}

TEST_P(SinkConformance, DefaultIsTheRunFolder) {
  const std::filesystem::path dir = fresh_test_dir("sink", GetParam().name + "-DefaultIsTheRunFolder");
  auto h = make_sink(dir, "");
  feed_all(*h);
  h->finish();
  EXPECT_FALSE(files_under(dir / kNode).empty()) << "nothing written to the node's run folder";
}

TEST_P(SinkConformance, FilesAreCompleteAtTheEndOfTheStream) {
  const std::filesystem::path dir = fresh_test_dir("sink", GetParam().name + "-FilesAreCompleteAtTheEndOfTheStream");
  const auto target = target_in(dir);
  auto h = make_sink(dir / "run", target.string());
  feed_all(*h);
  h->end_stream();
  const auto at_finish = written(target);
  h->close();
  EXPECT_FALSE(at_finish.empty());
  EXPECT_EQ(at_finish, written(target)) << "close() changed the files: finish() must leave them complete";
}

TEST_P(SinkConformance, AnUnwritablePathIsAnInvalidInput) {
  const std::filesystem::path dir = fresh_test_dir("sink", GetParam().name + "-AnUnwritablePathIsAnInvalidInput");
  { std::ofstream(dir / "a_file") << "in the way"; }
  const std::string bad = (dir / "a_file" / "sub" / "out").string();
  auto h = make_sink(dir / "run", bad);
  try {
    h->open();
    FAIL() << "open() accepted " << bad;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "a_file").string()), std::string::npos)
        << "the error names the path: " << e.what();
  }
}

TEST_P(SinkConformance, TheSameMessagesWriteTheSameBytes) {
  if (!GetParam().deterministic) GTEST_SKIP() << "the format stamps the time of writing";
  const std::filesystem::path a = fresh_test_dir("sink", GetParam().name + "-TheSameMessagesWriteTheSameBytes-a");
  const std::filesystem::path b = fresh_test_dir("sink", GetParam().name + "-TheSameMessagesWriteTheSameBytes-b");
  for (const auto& d : {a, b}) {
    auto h = make_sink(d / "run", target_in(d).string());
    feed_all(*h);
    h->finish();
  }
  EXPECT_EQ(written(target_in(a)), written(target_in(b)));
}

}  // namespace perspecta::testing::conformance
