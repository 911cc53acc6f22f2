// Seed 1 end to end in sim: each of the three controllers draws the two parallel lines, measured
// from the ink, within the targets (50.0 +- 0.5 mm long, 100.0 +- 0.5 mm apart, parallel within
// 0.5 degrees, straight within 0.3 mm); and bad geometry is an error before motion.
#include <gtest/gtest.h>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

class LinesPerController : public ::testing::TestWithParam<const char*> {};

TEST_P(LinesPerController, DrawsTheLinesWithinTheTargets) {
  const std::string name = GetParam();
  const auto dir = out_dir("lines_" + name);
  const RunResult r = run_testbed("run " + scenario("ur5_lines_" + name + ".yaml") +
                                  " --no-render --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = read_json(dir / "metrics.json");
  const auto& l = m["lines"];
  ASSERT_TRUE(l.contains("spacing_mm")) << m.dump(2);
  EXPECT_EQ(l["strokes"], 2);
  EXPECT_NEAR(l["line1_length_mm"].get<double>(), 50.0, 0.5);
  EXPECT_NEAR(l["line2_length_mm"].get<double>(), 50.0, 0.5);
  EXPECT_NEAR(l["spacing_mm"].get<double>(), 100.0, 0.5);
  EXPECT_LT(l["angle_deg"].get<double>(), 0.5);
  EXPECT_LT(l["line1_straightness_mm"].get<double>(), 0.3);
  EXPECT_LT(l["line2_straightness_mm"].get<double>(), 0.3);
  EXPECT_LT(l["start_point_error_mm"].get<double>(), 0.5);
  EXPECT_LT(l["end_point_error_mm"].get<double>(), 0.5);
}

INSTANTIATE_TEST_SUITE_P(Seed1, LinesPerController, ::testing::Values("ik", "rr", "jt"));

TEST(Lines, TaughtPointsCloserThanTheSpacingAreRejectedBeforeMotion) {
  const auto dir = out_dir("lines_close");
  const RunResult r =
      run_testbed("run " + scenario("ur5_lines_ik.yaml") +
                  " --set task.lines.end_on_paper_m=[0.0,0.0] --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("task.lines: the taught points are 72.1 mm apart, closer than the "
                          "line spacing (100.0 mm)"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir));
}

TEST(Lines, TaughtConfigurationOffThePaperIsRejectedBeforeMotion) {
  // Taught configurations whose pen tips are far outside the sheet.
  const RunResult r = run_testbed("validate " + scenario("ur5_lines_ik.yaml") +
                                  " --set task.lines.start_q_rad=[0,-1.57,0,-1.57,0,0] --set "
                                  "task.lines.end_q_rad=[0.5,-1.57,0,-1.57,0,0]");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lies off the paper"), std::string::npos) << r.output;
}

TEST(Lines, WrongSignGainIsRejected) {
  const RunResult r = run_testbed("validate " + scenario("ur5_lines_rr.yaml") +
                                  " --set controller.position_gain_1_s=-5");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("controller.position_gain_1_s: must be in [0, 1000], got -5"),
            std::string::npos)
      << r.output;
}

TEST(Lines, FreedriveTeachingNeedsABackendWithFreedrive) {
  const RunResult r = run_testbed("run " + scenario("ur5_lines_ik.yaml") +
                                  " --no-render --set task.lines.teach_in_freedrive=true --out " +
                                  out_dir("lines_teach").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("has no freedrive"), std::string::npos) << r.output;
}

TEST(Lines, CompareWritesOneTableForSeveralRuns) {
  const auto a = out_dir("cmp_a"), b = out_dir("cmp_b"), out = out_dir("cmp_out");
  ASSERT_EQ(run_testbed("run " + scenario("ur5_lines_ik.yaml") + " --no-render --out " + a.string())
                .exit_code,
            0);
  ASSERT_EQ(run_testbed("run " + scenario("ur5_lines_jt.yaml") + " --no-render --out " + b.string())
                .exit_code,
            0);
  const RunResult r =
      run_testbed("compare " + a.string() + " " + b.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string md = read_file(out / "comparison.md");
  EXPECT_NE(md.find("ur5\\_lines\\_ik"), std::string::npos) << md;
  EXPECT_NE(md.find("ur5\\_lines\\_jt"), std::string::npos) << md;
  EXPECT_TRUE(std::filesystem::exists(out / "comparison_error.png"));
  EXPECT_TRUE(std::filesystem::exists(a / "report.html"));
}

}  // namespace
}  // namespace testbed::app_test
