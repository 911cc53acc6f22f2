// `testbed report RUN_DIR` as a user runs it: a run folder whose report.html and plots/ are gone
// gets them back from log.csv and metrics.json alone, with the run's own figures in it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <set>
#include <string>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Leaves of a JSON document (every number, string, bool or null in it, arrays included): the
// rows the report's metrics table should have.
size_t leaf_count(const json& j) {
  if (!j.is_object() && !j.is_array()) return 1;
  size_t n = 0;
  for (const auto& child : j) n += leaf_count(child);
  return n;
}

std::set<std::string> files_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

struct HeadlineRow {
  std::string css_class;  // "pass", "fail" or "" (no target)
  double value = NAN;
};

// The headline table's row for `label`: its class and its number (the unit after it).
std::optional<HeadlineRow> headline_row(const std::string& html, const std::string& label) {
  const std::regex row("<tr(?: class=\"(pass|fail)\")?><td>" + label +
                       "</td><td class=\"num\">([-+0-9.e]+)[^<]*</td>");
  std::smatch m;
  if (!std::regex_search(html, m, row)) return std::nullopt;
  return HeadlineRow{m[1].str(), std::stod(m[2].str())};
}

TEST(ReportCommand, RewritesTheReportAndPlotsOfARunFolderFromItsFiles) {
  const fs::path dir = out_dir("report_command_" + std::to_string(getpid()));
  const RunResult run = run_testbed("run " + scenario("irb120_force_step.yaml") +
                                    " --no-render --out " + dir.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::set<std::string> plots_of_the_run = files_in(dir / "plots");
  ASSERT_FALSE(plots_of_the_run.empty());
  fs::remove(dir / "report.html");
  fs::remove_all(dir / "plots");

  const RunResult report = run_testbed("report " + dir.string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  // It prints the page's path, alone on its last line (a sanitizer build's LeakSanitizer may
  // print its suppression counts to stderr before it).
  const std::string path_line = (dir / "report.html").string() + "\n";
  ASSERT_GE(report.output.size(), path_line.size()) << report.output;
  EXPECT_EQ(report.output.substr(report.output.size() - path_line.size()), path_line)
      << report.output;
  EXPECT_TRUE(report.output.size() == path_line.size() ||
              report.output[report.output.size() - path_line.size() - 1] == '\n')
      << report.output;
  ASSERT_TRUE(fs::exists(dir / "report.html"));
  const std::string html = read_file(dir / "report.html");
  const json metrics = read_json(dir / "metrics.json");

  // The run's scenario in the title, and its outcome.
  const std::string name = metrics["scenario"].get<std::string>();
  EXPECT_EQ(name, "irb120_force_step");
  EXPECT_NE(html.find("<title>Run report: " + name), std::string::npos);
  EXPECT_NE(html.find("<strong>" + metrics["outcome"]["status"].get<std::string>() + "</strong>"),
            std::string::npos);

  // The headline figures are metrics.json's to the 3 significant digits shown, each marked
  // against the thesis's Table 3.1 for PID (rise 0.07 s, overshoot 2 %, 2 % settling 0.15 s)
  // and the 0.1 N steady-state band.
  ASSERT_EQ(metrics["force_control"]["controller"], "pid");
  const json& step = metrics["force_control"]["step"];
  struct Expected {
    const char* label;
    double value, limit;
  };
  const Expected expected[] = {
      {"rise time 10-90 %", step["rise_time_10_90_s"].get<double>(), 0.07},
      {"overshoot", step["overshoot_percent"].get<double>(), 2.0},
      {"settling time \\(2 %\\)", step["settling_time_2_s"].get<double>(), 0.15},
      {"steady-state error", step["steady_state_error_N"].get<double>(), 0.1},
  };
  for (const Expected& e : expected) {
    const std::optional<HeadlineRow> row = headline_row(html, e.label);
    ASSERT_TRUE(row) << "no headline row for " << e.label;
    EXPECT_NEAR(row->value, e.value, 0.005 * std::abs(e.value)) << e.label;
    EXPECT_EQ(row->css_class, std::abs(e.value) <= e.limit ? "pass" : "fail")
        << e.label << " = " << e.value << " against " << e.limit;
  }
  const std::optional<HeadlineRow> sim_time = headline_row(html, "sim time");
  ASSERT_TRUE(sim_time);
  EXPECT_NEAR(sim_time->value, metrics["run"]["sim_time_s"].get<double>(), 0.01);

  // Every value of metrics.json is a row of the full table.
  const size_t leaves = leaf_count(metrics);
  EXPECT_GT(leaves, 50u);
  EXPECT_NE(html.find("All metrics (" + std::to_string(leaves) + ")"), std::string::npos);
  size_t rows = 0;
  for (size_t at = html.find("<tr><td title="); at != std::string::npos;
       at = html.find("<tr><td title=", at + 1)) {
    ++rows;
  }
  EXPECT_EQ(rows, leaves);

  // The plots the run drew, drawn again: each a real PNG and SVG, and every image the page
  // shows is on disk.
  ASSERT_TRUE(fs::is_directory(dir / "plots"));
  EXPECT_EQ(files_in(dir / "plots"), plots_of_the_run);
  int png = 0, svg = 0;
  for (const std::string& f : files_in(dir / "plots")) {
    const std::string bytes = read_file(dir / "plots" / f);
    if (f.ends_with(".png")) {
      ++png;
      EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << f;
    } else if (f.ends_with(".svg")) {
      ++svg;
      EXPECT_NE(bytes.find("<svg"), std::string::npos) << f;
    }
  }
  EXPECT_GE(png, 2);
  EXPECT_EQ(png, svg);
  const std::regex img("<img src=\"([^\"]+)\"");
  int shown = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator();
       ++it, ++shown) {
    EXPECT_TRUE(fs::exists(dir / (*it)[1].str())) << (*it)[1].str();
  }
  EXPECT_GE(shown, 1);
  fs::remove_all(dir);
}

TEST(ReportCommand, AFolderThatIsNotThereIsExit2NamingIt) {
  const std::string missing = "/nonexistent/testbed_report_command";
  const RunResult r = run_testbed("report " + missing);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(missing));

  // A folder that is not a run folder: exit 2 naming what is missing, nothing written.
  const fs::path empty = out_dir("report_command_empty_" + std::to_string(getpid()));
  fs::create_directories(empty);
  const RunResult e = run_testbed("report " + empty.string());
  EXPECT_EQ(e.exit_code, 2) << e.output;
  EXPECT_NE(e.output.find((empty / "metrics.json").string()), std::string::npos) << e.output;
  EXPECT_FALSE(fs::exists(empty / "report.html"));
  fs::remove_all(empty);
}

}  // namespace
}  // namespace testbed::app_test
