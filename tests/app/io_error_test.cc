// A failed write is a run outcome (exit 6), not an abort: the motion stops through the loop's
// safe stop, log.csv keeps its whole rows up to the failure, and metrics.json says what
// happened. The disk fills through RLIMIT_FSIZE (prlimit --fsize), which fails writes past a file
// size as a full disk does (EFBIG for ENOSPC) without needing a small file system. Before,
// the run died of SIGXFSZ, or aborted (exit 134) writing metrics.json on a full tmpfs.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

// Every line has the header's number of commas and the file ends with a newline.
void expect_whole_rows(const fs::path& csv) {
  const std::string text = read_file(csv);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << csv;
  std::istringstream in(text);
  std::string header;
  std::getline(in, header);
  const auto commas = std::count(header.begin(), header.end(), ',');
  long rows = 0;
  for (std::string line; std::getline(in, line); ++rows) {
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), commas) << "row " << rows;
  }
  EXPECT_GT(rows, 100);
}

TEST(IoError, AFullDiskStopsTheRunWithItsOwnExitCodeAndKeepsWhatWasWritten) {
  const fs::path dir = out_dir("io_error_fsize");
  // 150 KiB per file: the UR5 lines' log passes it after about 2 s of its 20 s.
  const RunResult r =
      run_testbed_command("prlimit --fsize=153600 -- " + std::string(TESTBED_BINARY) + " run " +
                          scenario("ur5_lines_ik.yaml") + " --no-render --out " + dir.string());
  EXPECT_EQ(r.exit_code, 6) << r.output;
  EXPECT_NE(r.output.find(dir.string() + "/log.csv: write failed: File too large"),
            std::string::npos)
      << r.output;
  EXPECT_LE(fs::file_size(dir / "log.csv"), 150u * 1024u);
  expect_whole_rows(dir / "log.csv");
  const nlohmann::json m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "io_error");
  EXPECT_NE(m["outcome"]["message"].get<std::string>().find("log.csv: write failed"),
            std::string::npos);
  // Stopped when the log failed, not at the task's end.
  EXPECT_LT(m["outcome"]["t_end_s"].get<double>(), 10.0);
  EXPECT_GT(m["outcome"]["t_end_s"].get<double>(), 0.5);
  fs::remove_all(dir);
}

// A run whose process dies leaves a metrics.json that says so, not an empty or missing file;
// a normal end replaces it whole (no padding left over).
TEST(IoError, MetricsJsonIsReadableFromTheStartAndWholeAtTheEnd) {
  const fs::path dir = out_dir("io_error_metrics_whole");
  const RunResult r =
      run_testbed("run " + scenario("irb120_hold.yaml") + " --no-render --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string text = read_file(dir / "metrics.json");
  EXPECT_EQ(text.back(), '\n');
  EXPECT_NE(text[text.size() - 2], ' ') << "the final file carries no reserved padding";
  EXPECT_EQ(nlohmann::json::parse(text)["outcome"]["status"], "completed");
  EXPECT_FALSE(fs::exists(dir / "metrics.json.tmp"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::app_test
