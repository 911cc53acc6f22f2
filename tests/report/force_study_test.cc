#include "report/force_study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include "media_io/image_file.h"

#include "report/metrics.h"
#include "report/run_report.h"
#include "tests/report/markdown_rows.h"
#include "tests/report/plot_checks.h"
#include "tests/report/synthetic_force_run.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;
using testing::expect_valid_png;
using testing::expect_valid_svg;
using testing::md_rows;
using testing::read_file;
using testing::SyntheticForceRunOptions;
using testing::TempDir;
using testing::write_file;
using testing::write_synthetic_force_run;

bool has_cell(const std::vector<std::string>& row, const std::string& text) {
  return std::find(row.begin(), row.end(), text) != row.end();
}

// A metric as the tables print it, read back from the run's own metrics.json.
std::string printed(const fs::path& run, const std::string& key) {
  const auto value = metric_number(flatten_metrics(load_metrics(run / "metrics.json")), key);
  EXPECT_TRUE(value) << key;
  return value ? format_number(*value) : "";
}

bool plot_written(const fs::path& stem) {
  return fs::exists(fs::path(stem.string() + ".png")) ||
         fs::exists(fs::path(stem.string() + ".svg"));
}

void expect_valid_plot(const fs::path& stem) {
  const fs::path png = stem.string() + ".png";
  const fs::path svg = stem.string() + ".svg";
  EXPECT_TRUE(plot_written(stem)) << stem;
  if (fs::exists(png)) expect_valid_png(png);
  if (fs::exists(svg)) expect_valid_svg(svg);
}

class ForceStudyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    write_synthetic_force_run(run("pid"), {.controller = "pid", .tau_s = 0.05});
    write_synthetic_force_run(run("lqg"),
                              {.controller = "lqg", .tau_s = 0.04, .settled_2_percent = false});
    write_synthetic_force_run(run("imp"),
                              {.controller = "impedance_rls", .tau_s = 0.3, .with_rls = true});
    write_synthetic_force_run(
        run("imp_soft"),
        {.controller = "impedance_rls", .tau_s = 0.4, .true_stiffness_N_m = 900, .with_rls = true});
    write_run_report(run("pid"));  // so the study has a run report to link
    write_file(ident() / "summary.md", "# Identification\nK = 1818 N/m <fit>\n");
    write_file(ident() / "summary.json", "{}");
    write_file(ident() / "identification.json", "{}");
    media_io::write_image((ident() / "stiffness_fit.png").string(),
                          cv::Mat(60, 80, CV_8UC3, cv::Scalar(200, 180, 160)));

    ForceStudyInput input;
    input.title = "Force study";
    input.controllers = {{"PID", run("pid")}, {"LQG", run("lqg")}, {"Impedance", run("imp")}};
    input.extra_tables = {
        {"Stiffness sweep", {{"K 1818", run("imp")}, {"K 900", run("imp_soft")}}}};
    input.baseline = thesis_table_3_1();
    input.identification_dir = ident();
    written_ = write_force_study(input, out());
  }
  fs::path run(const std::string& name) const { return tmp_.path() / "runs" / name; }
  fs::path ident() const { return tmp_.path() / "identification"; }
  fs::path out() const { return tmp_.path() / "study"; }

  TempDir tmp_;
  std::vector<fs::path> written_;
};

TEST_F(ForceStudyTest, WritesEveryFile) {
  for (const char* name : {"force_table.md", "force_table.csv", "report.html"}) {
    EXPECT_TRUE(fs::exists(out() / name)) << name;
    EXPECT_TRUE(std::count(written_.begin(), written_.end(), out() / name)) << name;
  }
  expect_valid_plot(out() / "step_overlay");
  expect_valid_plot(out() / "rls_convergence");
  for (const fs::path& f : written_) EXPECT_TRUE(fs::exists(f)) << f;
}

TEST_F(ForceStudyTest, MarkdownRowsCarryTheRunsMetrics) {
  const std::string md = read_file(out() / "force_table.md");
  for (const char* name : {"pid", "lqg", "imp"}) {
    const std::string label = name == std::string("pid")   ? "PID"
                              : name == std::string("lqg") ? "LQG"
                                                           : "Impedance";
    const auto rows = md_rows(md, label);
    ASSERT_FALSE(rows.empty()) << label;
    const std::vector<std::string>& row = rows.front();
    EXPECT_EQ(row[1], name);  // the run folder
    for (const char* key :
         {"force_control.step.rise_time_10_90_s", "force_control.step.rise_time_5_95_s",
          "force_control.step.settling_time_5_s", "force_control.step.peak_force_N",
          "force_control.solve_time_us.mean", "force_control.solve_time_us.max"}) {
      EXPECT_TRUE(has_cell(row, printed(run(name), key))) << label << " " << key;
    }
    EXPECT_TRUE(has_cell(row, "completed")) << label;
  }
  // The analytic rise time, tau ln 9, is what the table shows.
  EXPECT_TRUE(has_cell(md_rows(md, "PID").front(), format_number(0.05 * std::log(9.0))));
  // A settling time never reached (null) reads "-".
  EXPECT_TRUE(has_cell(md_rows(md, "LQG").front(), "-"));
  EXPECT_FALSE(has_cell(md_rows(md, "LQG").front(), "null"));
  // Only the RLS run has estimates; the optional columns show because it does.
  EXPECT_TRUE(has_cell(md_rows(md, "Impedance").front(),
                       printed(run("imp"), "force_control.rls.stiffness_estimate_N_m")));
}

TEST_F(ForceStudyTest, ThesisRowsFollowTheirController) {
  const std::string md = read_file(out() / "force_table.md");
  const auto pid = md_rows(md, "PID");
  ASSERT_EQ(pid.size(), 2u);
  EXPECT_EQ(pid[1][1], "thesis Table 3.1");
  EXPECT_TRUE(has_cell(pid[1], "0.07"));
  EXPECT_TRUE(has_cell(pid[1], "0.15"));
  EXPECT_TRUE(has_cell(pid[1], "\\<2"));  // Markdown-escaped "<2"
  // Ours then the thesis', line after line.
  EXPECT_LT(md.find("| PID | pid |"), md.find("| PID | thesis Table 3.1 |"));
  EXPECT_EQ(md.find("| PID | thesis Table 3.1 |"), md.find('\n', md.find("| PID | pid |")) + 1);
  // Adaptive goes under the impedance_rls run; MPC has no run, so it comes last.
  EXPECT_LT(md.find("| Impedance | imp |"), md.find("| Adaptive | thesis Table 3.1 |"));
  ASSERT_EQ(md_rows(md, "MPC").size(), 1u);
  EXPECT_TRUE(has_cell(md_rows(md, "MPC")[0], "0.51"));
}

TEST_F(ForceStudyTest, ExtraTablesAndCsvHaveEveryRow) {
  const std::string md = read_file(out() / "force_table.md");
  EXPECT_NE(md.find("## Stiffness sweep"), std::string::npos);
  const auto soft = md_rows(md, "K 900");
  ASSERT_EQ(soft.size(), 1u);
  EXPECT_TRUE(has_cell(soft[0], "900"));

  const std::string csv = read_file(out() / "force_table.csv");
  EXPECT_EQ(csv.rfind("table,label,run,force_control.controller,", 0), 0u) << csv.substr(0, 200);
  EXPECT_NE(csv.find("\ncontrollers,PID,pid,pid," +
                     printed(run("pid"), "force_control.step.rise_time_10_90_s") + ","),
            std::string::npos);
  EXPECT_NE(csv.find("\ncontrollers,PID,thesis Table 3.1,pid,0.07,0.09,<2,0.12,0.15,"),
            std::string::npos);
  EXPECT_NE(csv.find("\nStiffness sweep,K 900,imp_soft,impedance_rls,"), std::string::npos);
  // Header plus 3 runs, 4 thesis rows and 2 sweep rows; every line with the same cell count.
  std::istringstream in(csv);
  std::string line;
  size_t lines = 0;
  const size_t commas = std::count(csv.begin(), csv.begin() + csv.find('\n'), ',');
  while (std::getline(in, line)) {
    ++lines;
    EXPECT_EQ(static_cast<size_t>(std::count(line.begin(), line.end(), ',')), commas) << line;
  }
  EXPECT_EQ(lines, 10u);
}

TEST_F(ForceStudyTest, PageShowsPlotsIdentificationAndLinksRuns) {
  const std::string html = read_file(out() / "report.html");
  const bool png = fs::exists(out() / "step_overlay.png");
  EXPECT_NE(html.find(png ? "src=\"step_overlay.png\"" : "src=\"step_overlay.svg\""),
            std::string::npos);
  EXPECT_NE(html.find(png ? "src=\"rls_convergence.png\"" : "src=\"rls_convergence.svg\""),
            std::string::npos);
  EXPECT_NE(html.find("src=\"../identification/stiffness_fit.png\""), std::string::npos);
  EXPECT_NE(html.find("href=\"../identification/summary.json\""), std::string::npos);
  EXPECT_NE(html.find("href=\"../identification/identification.json\""), std::string::npos);
  EXPECT_NE(html.find("href=\"../identification/summary.md\""), std::string::npos);
  EXPECT_NE(html.find("K = 1818 N/m &lt;fit&gt;"), std::string::npos);  // escaped, verbatim
  EXPECT_NE(html.find("<a href=\"../runs/pid/report.html\">PID</a>"), std::string::npos);
  // Runs without a report.html are named but not linked (no dangling link).
  EXPECT_EQ(html.find("../runs/lqg/report.html"), std::string::npos);

  // Every local link resolves.
  const std::regex link(R"re((?:href|src)="([^"]*)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it) {
    EXPECT_TRUE(fs::exists(out() / (*it)[1].str())) << (*it)[1];
  }
}

TEST(ForceStudy, MissingRunFolderIsAnErrorNamingItBeforeWriting) {
  TempDir tmp;
  write_synthetic_force_run(tmp.path() / "pid");
  ForceStudyInput input;
  input.controllers = {{"PID", tmp.path() / "pid"}, {"LQG", tmp.path() / "no_such_run"}};
  try {
    write_force_study(input, tmp.path() / "study");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path() / "no_such_run").string()), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "study"));

  // The same for a run named only in an extra table, and for a folder without metrics.json.
  input.controllers = {{"PID", tmp.path() / "pid"}};
  fs::create_directories(tmp.path() / "empty");
  input.extra_tables = {{"sweep", {{"K", tmp.path() / "empty"}}}};
  try {
    write_force_study(input, tmp.path() / "study");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path() / "empty" / "metrics.json").string()),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(write_force_study(ForceStudyInput{}, tmp.path() / "study"), std::invalid_argument);
}

TEST(ForceStudy, WithoutRlsRunsOrIdentificationLeavesThoseOut) {
  TempDir tmp;
  write_synthetic_force_run(tmp.path() / "pid");
  ForceStudyInput input;
  input.controllers = {{"PID", tmp.path() / "pid"}};
  input.identification_dir = tmp.path() / "not_there";
  write_force_study(input, tmp.path() / "study");
  EXPECT_TRUE(plot_written(tmp.path() / "study" / "step_overlay"));
  EXPECT_FALSE(plot_written(tmp.path() / "study" / "rls_convergence"));
  const std::string html = read_file(tmp.path() / "study" / "report.html");
  EXPECT_EQ(html.find("rls_convergence"), std::string::npos);
  EXPECT_NE(html.find("No identification results"), std::string::npos);
  // No baseline given: no thesis rows.
  EXPECT_EQ(read_file(tmp.path() / "study" / "force_table.md").find("thesis"), std::string::npos);
}

}  // namespace
}  // namespace testbed::report
