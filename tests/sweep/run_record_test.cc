// Why a failed run failed: its own message, not what a sanitizer build appends to stderr.
#include <gtest/gtest.h>

#include <fstream>

#include "sweep/run_record.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("testbed_run_record_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(RunRecord, FailureMessageSkipsLeakSanitizerStatistics) {
  const fs::path d = fresh("lsan");
  std::ofstream(d / kStderrFile) << "note: a warning\nsafety stop: tool force 5.3 N > 5.1 N\n"
                                    "-----------------------------------------------------\n"
                                    "Suppressions used:\n  count      bytes template\n"
                                    "   4750     143202 libfontconfig.so\n"
                                    "-----------------------------------------------------\n\n";
  EXPECT_EQ(last_lines(d / kStderrFile, 2),
            "note: a warning\nsafety stop: tool force 5.3 N > 5.1 N");
  EXPECT_EQ(failure_message(d), "note: a warning\nsafety stop: tool force 5.3 N > 5.1 N");
}

TEST(RunRecord, FailureMessagePrefersTheRunsOwnOutcome) {
  const fs::path d = fresh("metrics");
  std::ofstream(d / kStderrFile) << "something else\n";
  std::ofstream(d / "metrics.json")
      << R"({"outcome": {"status": "safety_stop", "message": "safety stop: force over the limit"}})";
  EXPECT_EQ(failure_message(d), "safety stop: force over the limit");
  // Unreadable metrics: the stderr.
  std::ofstream(d / "metrics.json") << "{\"outc";
  EXPECT_EQ(failure_message(d), "something else");
}

}  // namespace
}  // namespace testbed::sweep
