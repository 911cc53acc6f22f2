// The models' 1 ms physics step against the 0.5 ms step it replaced (issue 14): the ink's
// lines and square within 0.05 mm of what the 0.5 ms models drew, and the force step's metrics
// within 5 %. The pinned figures are the metrics.json of the shipped scenarios run at commit
// 50569ec (timestep 0.0005, the IRB120's contacts at solref 0.001), so they are an independent
// record of the old physics, not something the new code computes. A change that moves a
// result further than this is a change of the simulated physics and must say so.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

constexpr double kInkToleranceMm = 0.05;
constexpr double kForceMetricToleranceRel = 0.05;

struct Pinned {
  const char* key;  // JSON pointer into metrics.json
  double value;     // at 0.5 ms (commit 50569ec)
};

nlohmann::json run_metrics(const std::string& scenario_file, const std::string& test_name) {
  const auto dir = out_dir(test_name);
  const RunResult r =
      run_testbed("run " + scenario(scenario_file) + " --no-render --out " + dir.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_json(dir / "metrics.json");
}

double at(const nlohmann::json& metrics, const char* pointer) {
  return metrics.at(nlohmann::json::json_pointer(pointer)).get<double>();
}

TEST(PhysicsFidelity, TheTwoLinesAreWithin50UmOfTheHalfMillisecondStep) {
  const nlohmann::json m = run_metrics("ur5_lines_ik.yaml", "fidelity_lines");
  EXPECT_DOUBLE_EQ(at(m, "/physics/timestep_s"), 0.001);
  for (const Pinned& p : std::vector<Pinned>{{"/lines/line1_length_mm", 50.0037951},
                                             {"/lines/line2_length_mm", 50.0039315},
                                             {"/lines/spacing_mm", 100.0015535},
                                             {"/lines/line1_straightness_mm", 0.0299728},
                                             {"/lines/line2_straightness_mm", 0.0269296},
                                             {"/lines/start_point_error_mm", 0.0003159},
                                             {"/lines/end_point_error_mm", 0.0162639},
                                             {"/ink/length_mm", 100.0934855},
                                             {"/ink/z_mean_base_mm", 1.9752041}}) {
    EXPECT_NEAR(at(m, p.key), p.value, kInkToleranceMm) << p.key;
  }
  EXPECT_EQ(at(m, "/lines/strokes"), 2);
  EXPECT_EQ(at(m, "/ink/single_sample_dropouts"), 0);
}

TEST(PhysicsFidelity, TheSquareIsWithin50UmOfTheHalfMillisecondStep) {
  const nlohmann::json m = run_metrics("demo.yaml", "fidelity_square");
  for (const Pinned& p : std::vector<Pinned>{{"/square/side_x_mm", 50.0046595},
                                             {"/square/side_y_mm", 50.0029002},
                                             {"/square/perimeter_mm", 200.0547465},
                                             {"/ink/z_mean_base_mm", 1.9752607}}) {
    EXPECT_NEAR(at(m, p.key), p.value, kInkToleranceMm) << p.key;
  }
  EXPECT_EQ(at(m, "/ink/strokes"), 1);
}

TEST(PhysicsFidelity, TheForceStepIsWithin5PercentOfTheHalfMillisecondStep) {
  const nlohmann::json m = run_metrics("irb120_force_step.yaml", "fidelity_force");
  for (const Pinned& p :
       std::vector<Pinned>{{"/force_control/step/rise_time_10_90_s", 0.0558624},
                           {"/force_control/step/rise_time_5_95_s", 0.2038452},
                           {"/force_control/step/settling_time_2_s", 0.22},
                           {"/force_control/step/peak_force_N", 5.1170017},
                           {"/force_control/step_measured/rise_time_10_90_s", 0.1034060},
                           {"/force_control/step_measured/settling_time_2_s", 0.24},
                           {"/force_control/step_measured/peak_force_N", 5.2388935},
                           {"/force_control/rms_error_true_N", 0.4011049}}) {
    EXPECT_NEAR(at(m, p.key), p.value, kForceMetricToleranceRel * p.value) << p.key;
  }
  // An overshoot of 2.3 % is itself a small number: held to 5 % of it, i.e. 0.12 points.
  EXPECT_NEAR(at(m, "/force_control/step/overshoot_percent"), 2.3400332,
              kForceMetricToleranceRel * 2.3400332);
}

}  // namespace
}  // namespace testbed::app_test
