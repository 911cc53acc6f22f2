#include "report/run_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include "media_io/image_file.h"

#include "report/metrics.h"
#include "report/text_escape.h"
#include "tests/report/plot_checks.h"
#include "tests/report/synthetic_run.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;
using testing::expect_valid_png;
using testing::expect_valid_svg;
using testing::read_file;
using testing::SyntheticRunOptions;
using testing::TempDir;
using testing::write_file;
using testing::write_synthetic_run;

// Every href/src target in a page.
std::set<std::string> links(const std::string& html) {
  std::set<std::string> out;
  const std::regex link(R"re((?:href|src)="([^"]*)")re");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), link); it != std::sregex_iterator();
       ++it) {
    out.insert((*it)[1]);
  }
  return out;
}

TEST(RunReport, NamesEveryMetricWithItsValue) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run);
  const fs::path html_file = write_run_report(run);
  EXPECT_EQ(html_file, run / "report.html");
  ASSERT_TRUE(fs::exists(html_file));
  const std::string html = read_file(html_file);

  // Spot checks with literal values, so a formatting regression shows here...
  EXPECT_NE(html.find("draw_tip_error_rms_mm"), std::string::npos);
  EXPECT_NE(html.find(">0.25<"), std::string::npos);
  EXPECT_NE(html.find(">2.12<"), std::string::npos);  // three significant digits on pages
  EXPECT_NE(html.find(">49.5<"), std::string::npos);
  EXPECT_NE(html.find(">180<"), std::string::npos);
  EXPECT_NE(html.find("completed &lt;ok&gt;"), std::string::npos);  // escaped, not markup
  EXPECT_EQ(html.find("<ok>"), std::string::npos);
  EXPECT_NE(html.find("synthetic (run1)"), std::string::npos);

  // ...and every leaf of metrics.json, row by row: its name, then its value in the next cell.
  const auto metrics = flatten_metrics(load_metrics(run / "metrics.json"));
  ASSERT_GT(metrics.size(), 10u);
  for (const FlatMetric& m : metrics) {
    const std::string name = m.key.substr(m.key.find('.') + 1);
    const std::string row = "\">" + html_escape(name) + "</td><td";
    const size_t at = html.find("title=\"" + html_escape(m.key) + row);
    ASSERT_NE(at, std::string::npos) << m.key;
    const size_t value_at =
        html.find(">" + html_escape(format_value_for_page(m.value)) + "</td></tr>", at);
    EXPECT_LT(value_at, html.find("</tr>", at) + 5) << m.key;
  }
}

// The page opens with what a reader came for: the outcome, the headline figures against their
// targets with pass/fail marks, then the picture; the full table comes after, collapsed.
TEST(RunReport, TheSummaryComesFirstAndNamesTheHeadlineFigures) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run, SyntheticRunOptions{.perimeter_error_mm = 2.5});
  std::ofstream(run / "paper.png") << "a paper";
  const std::string html = read_file(write_run_report(run));
  const size_t summary = html.find("<section id=\"summary\">");
  const size_t metrics = html.find("<details id=\"metrics\">");
  ASSERT_NE(summary, std::string::npos);
  ASSERT_NE(metrics, std::string::npos);
  EXPECT_LT(summary, metrics);
  EXPECT_LT(summary, html.find("<h2>Plots</h2>"));
  const std::string top = html.substr(summary, metrics - summary);
  EXPECT_NE(top.find("&#10004; <strong>completed</strong>"), std::string::npos) << top;
  // The square's perimeter error (2.5 mm) fails its 2 mm target; the tip error (0.25 mm rms)
  // fails 0.1 mm: both marked.
  EXPECT_NE(top.find("<tr class=\"fail\"><td>perimeter error</td><td class=\"num\">2.5 mm</td>"
                     "<td>|e| &lt;= 2 mm</td><td>&#10008;</td></tr>"),
            std::string::npos)
      << top;
  EXPECT_NE(top.find("<td>tip tracking error while drawing (rms)</td><td class=\"num\">0.25 mm"),
            std::string::npos)
      << top;
  EXPECT_NE(top.find("tip_path"), std::string::npos);   // the main plot
  EXPECT_NE(top.find("paper.png"), std::string::npos);  // ... beside the paper, when there is one
}

TEST(RunReport, PageNumbersKeepTheDigitsThatMeanSomething) {
  EXPECT_EQ(format_for_page(0.0558624), "0.0559");
  EXPECT_EQ(format_for_page(9.96613e-05), "1e-4");
  EXPECT_EQ(format_for_page(-2.3e-7), "-2e-7");
  EXPECT_EQ(format_for_page(1818.18), "1818");
  EXPECT_EQ(format_for_page(125.0), "125");
  EXPECT_EQ(format_for_page(0.0), "0");
  EXPECT_EQ(format_for_page(std::nan("")), "-");
}

TEST(RunReport, WritesValidPlotsAndLinksEach) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run, SyntheticRunOptions{.with_pose_errors = true});
  const std::string html = read_file(write_run_report(run));
  const std::set<std::string> linked = links(html);

  std::set<std::string> stems;
  for (const auto& entry : fs::directory_iterator(run / "plots")) {
    const fs::path& file = entry.path();
    const std::string rel = "plots/" + file.filename().string();
    EXPECT_TRUE(linked.count(rel)) << rel << " is not linked from report.html";
    if (file.extension() == ".png") expect_valid_png(file);
    if (file.extension() == ".svg") expect_valid_svg(file);
    stems.insert(file.stem().string());
  }
  // Each plot exists in at least one format; PNG and SVG when the drivers are installed.
  for (const char* stem : {"tracking_error", "rotation_error", "tip_path", "tool_force"}) {
    EXPECT_TRUE(stems.count(stem)) << stem;
    EXPECT_TRUE(fs::exists(run / "plots" / (std::string(stem) + ".png")) ||
                fs::exists(run / "plots" / (std::string(stem) + ".svg")))
        << stem;
  }
  // Every local link resolves: no dangling plot or media references.
  for (const std::string& target : linked) EXPECT_TRUE(fs::exists(run / target)) << target;
}

TEST(RunReport, SkipsPlotsWhoseColumnsAreAbsent) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run);  // no pos_error_mm / rot_error_deg columns
  write_run_report(run);
  EXPECT_FALSE(fs::exists(run / "plots" / "rotation_error.png"));
  EXPECT_FALSE(fs::exists(run / "plots" / "rotation_error.svg"));
  EXPECT_TRUE(fs::exists(run / "plots" / "tracking_error.png") ||
              fs::exists(run / "plots" / "tracking_error.svg"));
}

TEST(RunReport, WorksWithMetricsOnly) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run);
  fs::remove(run / "log.csv");
  fs::remove(run / "ink.csv");
  const std::string html = read_file(write_run_report(run));
  EXPECT_NE(html.find("No plots"), std::string::npos);
  EXPECT_NE(html.find(">0.25<"), std::string::npos);
}

TEST(RunReport, ShowsPaperVideosAndStills) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run);
  const cv::Mat image(60, 80, CV_8UC3, cv::Scalar(200, 180, 160));
  media_io::write_image((run / "paper.png").string(), image);
  write_file(run / "overview.mp4", "not really a video");
  write_file(run / "tool closeup.mp4", "not really a video");
  for (int i = 0; i < 5; ++i) {
    fs::create_directories(run / "frames" / "overview");
    media_io::write_image(
        (run / "frames" / "overview" / ("frame_00000" + std::to_string(i) + ".png")).string(),
        image);
  }
  const std::string html = read_file(write_run_report(run));
  EXPECT_NE(html.find("<img src=\"paper.png\""), std::string::npos);
  EXPECT_NE(html.find("<video controls preload=\"metadata\" src=\"overview.mp4\">"),
            std::string::npos);
  EXPECT_NE(html.find("src=\"tool%20closeup.mp4\""), std::string::npos);
  // First, middle and last still, not all five.
  EXPECT_NE(html.find("frames/overview/frame_000000.png"), std::string::npos);
  EXPECT_NE(html.find("frames/overview/frame_000002.png"), std::string::npos);
  EXPECT_NE(html.find("frames/overview/frame_000004.png"), std::string::npos);
  EXPECT_EQ(html.find("frames/overview/frame_000001.png"), std::string::npos);
}

TEST(RunReport, MissingMetricsIsAnErrorNamingThePath) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run);
  fs::remove(run / "metrics.json");
  try {
    write_run_report(run);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((run / "metrics.json").string()), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(write_run_report(tmp.path() / "no_such_run"), std::runtime_error);
}

TEST(RunReport, InvalidMetricsIsAnErrorNamingThePath) {
  TempDir tmp;
  const fs::path run = tmp.path() / "run1";
  write_synthetic_run(run);
  write_file(run / "metrics.json", "{ not json");
  try {
    write_run_report(run);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("metrics.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace testbed::report
