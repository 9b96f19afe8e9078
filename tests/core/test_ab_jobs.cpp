// Sweeps as separate processes: `perspecta ab --jobs N`, and GNU parallel (--joblog,
// --resume-failed) running `perspecta run --variant` with `perspecta ab --merge` (issue 13).
#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using perspecta_test::run_perspecta;
using perspecta_test::slurp;

namespace {

const std::string kChain = std::string(TEST_CONFIG_DIR) + "/valid/chain.yaml";

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

}  // namespace

TEST(AbJobs, VariantsAsProcessesGiveTheInProcessNumbersAndOneReport) {
  const auto dir = perspecta_test::temp_dir("ab-jobs");
  const auto jobs = run_perspecta("ab " + kChain + " --jobs 2 --out " + (dir / "jobs").string() + " --quiet");
  ASSERT_EQ(jobs.exit_code, 0) << jobs.err;
  EXPECT_NE(jobs.out.find("identical input in every variant"), std::string::npos) << jobs.out;
  const auto inproc = run_perspecta("ab " + kChain + " --out " + (dir / "one").string() + " --quiet");
  ASSERT_EQ(inproc.exit_code, 0) << inproc.err;
  for (const char* v : {"small", "large"}) {
    EXPECT_EQ(slurp(dir / "jobs" / "variants" / v / "metrics.jsonl"), slurp(dir / "one" / "variants" / v / "metrics.jsonl")) << v;
    EXPECT_EQ(slurp(dir / "jobs" / "variants" / v / "inputs.jsonl"), slurp(dir / "one" / "variants" / v / "inputs.jsonl")) << v;
  }
  const std::string md = slurp(dir / "jobs" / "report" / "report.md");
  for (const char* needle : {"small", "large", "metric.value"}) EXPECT_NE(md.find(needle), std::string::npos) << needle;
}

TEST(AbJobs, GnuParallelJoblogResumeFailedThenMerge) {
  if (std::system("parallel --version >/dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  const auto dir = perspecta_test::temp_dir("ab-parallel");
  const auto list = run_perspecta("ab " + kChain + " --list");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  ASSERT_EQ(lines(list.out), (std::vector<std::string>{"small", "large"}));
  std::ofstream(dir / "variants.txt") << list.out;
  // Variant "large" fails on its first attempt (as a machine going away would).
  std::ofstream(dir / "job.sh") << "if [ \"$1\" = large ] && [ ! -e " << (dir / "failed-once").string() << " ]; then touch "
                                << (dir / "failed-once").string() << "; exit 3; fi\nexec " << PERSPECTA_BINARY_DIR
                                << "/bin/perspecta --plugin-path " << TEST_PLUGIN_DIR << " run " << kChain
                                << " --variant \"$1\" --out " << (dir / "sweep" / "variants").string() << "/\"$1\" --quiet\n";
  const std::string job = "sh " + (dir / "job.sh").string() + " {}";
  const std::string parallel = "parallel --will-cite --jobs 2 --joblog " + (dir / "jobs.log").string();
  const std::string first = parallel + " " + job + " :::: " + (dir / "variants.txt").string() + " >/dev/null 2>&1";
  EXPECT_NE(std::system(first.c_str()), 0);   // parallel's exit code: the number of failed jobs
  const std::string again = parallel + " --resume-failed " + job + " :::: " + (dir / "variants.txt").string() + " >/dev/null 2>&1";
  EXPECT_EQ(std::system(again.c_str()), 0);
  // The joblog: "small" ran once, "large" twice (exit 3, then 0).
  int small = 0, large_failed = 0, large_ok = 0;
  for (const auto& l : lines(slurp(dir / "jobs.log"))) {
    if (l.rfind("Seq", 0) == 0) continue;
    std::istringstream f(l);
    std::vector<std::string> col;
    for (std::string c; std::getline(f, c, '\t');) col.push_back(c);
    ASSERT_GE(col.size(), 9u) << l;
    if (col[8].find(" small") != std::string::npos) ++small;
    else if (col[6] == "3") ++large_failed;
    else if (col[6] == "0") ++large_ok;
  }
  EXPECT_EQ(small, 1);
  EXPECT_EQ(large_failed, 1);
  EXPECT_EQ(large_ok, 1);
  const auto merged = run_perspecta("ab " + kChain + " --merge " + (dir / "sweep").string());
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("identical input in every variant"), std::string::npos) << merged.out;
  EXPECT_TRUE(fs::exists(dir / "sweep" / "report" / "report.md"));
}

TEST(AbJobs, MergeNamesAMissingVariantRun) {
  const auto dir = perspecta_test::temp_dir("ab-merge-missing");
  ASSERT_EQ(run_perspecta("run " + kChain + " --variant small --out " + (dir / "variants" / "small").string() + " --quiet")
                .exit_code,
            0);
  const auto r = run_perspecta("ab " + kChain + " --merge " + dir.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("variant 'large' has no run"), std::string::npos) << r.err;
}
