#include "report/force_plots.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "report/run_plots.h"
#include "report/run_report.h"
#include "tests/report/plot_checks.h"
#include "tests/report/synthetic_force_run.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;
using testing::kSyntheticApproachStart_s;
using testing::read_file;
using testing::SyntheticForceRunOptions;
using testing::TempDir;
using testing::write_synthetic_force_run;
using testing::write_synthetic_run;

std::set<std::string> stems(const std::vector<RunPlot>& plots) {
  std::set<std::string> out;
  for (const RunPlot& p : plots) {
    if (!p.files.empty()) out.insert(p.stem);
  }
  return out;
}

const LineChart* find_chart(const std::vector<NamedChart>& charts, const std::string& stem) {
  for (const NamedChart& c : charts) {
    if (c.stem == stem) return &c.chart;
  }
  return nullptr;
}

TEST(ForcePlots, ForceLogGetsForcePlotsAndNoDrawingPlots) {
  TempDir tmp;
  const fs::path run = tmp.path() / "imp";
  write_synthetic_force_run(run, {.controller = "impedance_rls", .tau_s = 0.3, .with_rls = true});
  const std::vector<RunPlot> plots = write_run_plots(load_run(run), run / "plots");
  const std::set<std::string> made = stems(plots);
  for (const char* stem :
       {"force_tracking", "force_command", "rls_estimates_stiffness", "rls_estimates_damping"}) {
    EXPECT_TRUE(made.count(stem)) << stem;
  }
  for (const char* stem : {"tracking_error", "rotation_error", "tip_path", "tool_force"}) {
    EXPECT_FALSE(made.count(stem)) << stem;
  }
  for (const RunPlot& p : plots) {
    for (const fs::path& f : p.files) {
      if (f.extension() == ".png") testing::expect_valid_png(f);
      if (f.extension() == ".svg") testing::expect_valid_svg(f);
    }
  }
}

TEST(ForcePlots, TrackingStartsAtTheApproachAndRlsShowsTheTruth) {
  TempDir tmp;
  const fs::path run = tmp.path() / "imp";
  write_synthetic_force_run(run, {.controller = "impedance_rls",
                                  .true_stiffness_N_m = 1818.2,
                                  .true_damping_N_s_m = 12.5,
                                  .with_rls = true});
  const std::vector<NamedChart> charts = force_run_charts(load_run(run), "");
  const LineChart* tracking = find_chart(charts, "force_tracking");
  ASSERT_TRUE(tracking);
  ASSERT_EQ(tracking->series.size(), 3u);  // measured, true, reference
  for (const Series& s : tracking->series) {
    ASSERT_FALSE(s.x.empty());
    EXPECT_NEAR(s.x.front(), kSyntheticApproachStart_s, 1e-9) << s.label;  // no home/tare rows
  }
  EXPECT_EQ(tracking->series.back().style, Series::Style::kDashed);

  const LineChart* stiffness = find_chart(charts, "rls_estimates_stiffness");
  ASSERT_TRUE(stiffness);
  ASSERT_EQ(stiffness->series.size(), 2u);
  const Series& truth = stiffness->series[1];
  EXPECT_EQ(truth.style, Series::Style::kDashed);
  EXPECT_DOUBLE_EQ(truth.y.front(), 1818.2);
  // The true line spans the control phase, where the estimate exists.
  EXPECT_NEAR(truth.x.front(), testing::kSyntheticControlStart_s, 1e-9);
  const LineChart* damping = find_chart(charts, "rls_estimates_damping");
  ASSERT_TRUE(damping);
  EXPECT_DOUBLE_EQ(damping->series[1].y.front(), 12.5);
}

TEST(ForcePlots, NoRlsPlotsWithoutEstimates) {
  TempDir tmp;
  const fs::path run = tmp.path() / "pid";
  write_synthetic_force_run(run);  // RLS columns present but all nan
  const std::set<std::string> made = stems(write_run_plots(load_run(run), run / "plots"));
  EXPECT_TRUE(made.count("force_tracking"));
  EXPECT_TRUE(made.count("force_command"));
  EXPECT_FALSE(made.count("rls_estimates_stiffness"));
  EXPECT_FALSE(made.count("rls_estimates_damping"));
}

TEST(ForcePlots, DrawingLogGetsNoForcePlots) {
  TempDir tmp;
  const fs::path run = tmp.path() / "draw";
  write_synthetic_run(run);
  const std::set<std::string> made = stems(write_run_plots(load_run(run), run / "plots"));
  EXPECT_TRUE(made.count("tracking_error"));
  EXPECT_TRUE(made.count("tip_path"));
  for (const char* stem :
       {"force_tracking", "force_command", "rls_estimates_stiffness", "rls_estimates_damping"}) {
    EXPECT_FALSE(made.count(stem)) << stem;
  }
}

TEST(ForcePlots, RunReportShowsThem) {
  TempDir tmp;
  const fs::path run = tmp.path() / "imp";
  write_synthetic_force_run(run, {.controller = "impedance_rls", .with_rls = true});
  const std::string html = read_file(write_run_report(run));
  for (const char* stem : {"force_tracking", "force_command", "rls_estimates_stiffness"}) {
    const bool png = fs::exists(run / "plots" / (std::string(stem) + ".png"));
    EXPECT_NE(html.find("src=\"plots/" + std::string(stem) + (png ? ".png" : ".svg") + "\""),
              std::string::npos)
        << stem;
  }
  EXPECT_NE(html.find("rise_time_10_90_s"), std::string::npos);
}

}  // namespace
}  // namespace testbed::report
