// End to end: the demo recorded by `testbed run`, then its log.csv replayed through the replay
// backend (arm and tool force) with the same task. The task sees the recorded states and
// forces, so every metric that derives from them is the recording's: the cycles, the phases
// and their times, the ink's samples, strokes and forces, the pen-down checks exactly; the
// positions (ink, square, tracking) to 1e-12 relative, because the log holds the flange's
// rotation as a rotation vector, and the matrix rebuilt from it differs from the simulation's
// in the last bit (the tip 120 mm out moves by ~1e-16 m). A force task replayed gets the
// recorded phases, measured forces and commands; what came from the sim's truth it cannot.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string replay_args(const fs::path& log, const fs::path& out) {
  return scenario("demo.yaml") + " --no-render --out " + out.string() +
         " --set devices.arm.backend=replay --set devices.arm.replay.log=" + log.string() +
         " --set devices.tool_force.backend=replay";
}

// Each case its own folder (ctest runs the cases of this binary in parallel processes), and in
// it the recording: the demo in sim.
class ReplayRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = out_dir(std::string("replay_") +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
    const RunResult r =
        run_testbed("run " + scenario("demo.yaml") + " --no-render --out " + recorded().string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  fs::path work_dir() const { return dir_; }
  fs::path recorded() const { return dir_ / "recorded"; }

 private:
  fs::path dir_;
};

std::vector<std::vector<std::string>> read_csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

TEST_F(ReplayRun, TheDemoReplayedGivesTheRecordingsMetrics) {
  const fs::path out = work_dir() / "replayed";
  const RunResult r = run_testbed("run " + replay_args(recorded() / "log.csv", out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("demo: completed after 24.57 s sim time (3071 cycles"));
  const auto rec = read_json(recorded() / "metrics.json");
  const auto rep = read_json(out / "metrics.json");
  EXPECT_EQ(rep["backends"]["arm"], "replay");
  EXPECT_EQ(rep["backends"]["tool_force"], "replay");
  EXPECT_FALSE(rep.contains("physics"));  // no simulation ran

  // What comes from the recorded times and forces: the same, bit for bit.
  EXPECT_EQ(rep["outcome"], rec["outcome"]);
  EXPECT_EQ(rep["run"]["cycles"], 3071);
  EXPECT_EQ(rep["run"]["cycles"], rec["run"]["cycles"]);
  EXPECT_EQ(rep["run"]["phases"], rec["run"]["phases"]);
  EXPECT_EQ(rep["run"]["missed_cycles"], 0);
  EXPECT_EQ(rep["force"], rec["force"]);
  for (const char* k :
       {"samples", "strokes", "single_sample_dropouts", "force_max_N", "force_mean_N"}) {
    EXPECT_EQ(rep["ink"][k], rec["ink"][k]) << k;
  }
  EXPECT_EQ(rep["ink"]["samples"], 2429);
  EXPECT_EQ(rep["tracking"]["pen_downs_checked"], rec["tracking"]["pen_downs_checked"]);
  EXPECT_NEAR(rep["force"]["tool_force_mean_drawing_N"].get<double>(), 2.116, 0.01);

  // What comes from the recorded flange pose: the same to the rotation vector's rounding.
  const auto near = [](const nlohmann::json& a, const nlohmann::json& b, const std::string& k) {
    EXPECT_NEAR(a.get<double>(), b.get<double>(), 1e-12 * (1.0 + std::abs(b.get<double>()))) << k;
  };
  for (const char* k : {"length_mm", "extent_x_mm", "extent_y_mm", "z_mean_base_mm"}) {
    near(rep["ink"][k], rec["ink"][k], std::string("ink.") + k);
  }
  for (const auto& [k, v] : rec["square"].items()) near(rep["square"][k], v, "square." + k);
  for (const auto& [k, v] : rec["tracking"].items()) near(rep["tracking"][k], v, "tracking." + k);
  // A real square: 50 mm sides, drawn by the recorded arm.
  EXPECT_NEAR(rep["square"]["side_x_mm"].get<double>(), 50.0, 0.05);
  EXPECT_NEAR(rep["square"]["perimeter_mm"].get<double>(), 200.05, 0.01);

  // The task saw the recorded states at the recorded times: its commands are the recording's.
  const auto rec_log = read_csv(recorded() / "log.csv");
  const auto rep_log = read_csv(out / "log.csv");
  ASSERT_EQ(rep_log.size(), rec_log.size());
  ASSERT_EQ(rep_log[0], rec_log[0]);
  for (size_t c = 0; c < rec_log[0].size(); ++c) {
    if (rec_log[0][c].rfind("q_cmd_", 0) != 0 && rec_log[0][c] != "t_s") continue;
    for (size_t row = 1; row < rec_log.size(); ++row) {
      ASSERT_EQ(rep_log[row][c], rec_log[row][c]) << rec_log[0][c] << " line " << row + 1;
    }
  }
}

// The arm alone put on replay: the cell's sensors whose columns the recording has follow it
// (the demo's tool force), as a UR's tool force follows a UR arm; the run is the recording's.
TEST_F(ReplayRun, TheArmAloneOnReplayTakesTheRecordedSensorsWithIt) {
  const fs::path out = work_dir() / "arm_only";
  const RunResult r =
      run_testbed("run " + scenario("demo.yaml") + " --no-render --out " + out.string() +
                  " --set devices.arm.backend=replay --set devices.arm.replay.log=" +
                  (recorded() / "log.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rec = read_json(recorded() / "metrics.json");
  const auto rep = read_json(out / "metrics.json");
  EXPECT_EQ(rep["backends"]["tool_force"], "replay");
  EXPECT_EQ(rep["ink"]["samples"], 2429);
  EXPECT_EQ(rep["ink"]["force_mean_N"], rec["ink"]["force_mean_N"]);
  std::ifstream resolved(out / "scenario.resolved.yaml");
  const std::string text((std::istreambuf_iterator<char>(resolved)), {});
  EXPECT_THAT(text, HasSubstr("  tool_force:\n    backend: \"replay\""));
}

TEST_F(ReplayRun, ARecordingCutShortEndsTheRunCleanlyAtItsLastRow) {
  // The first 1000 cycles (8 s of 24.6): the task is mid-square when the recording ends.
  const fs::path cut = work_dir() / "first_1000_rows.csv";
  {
    std::ifstream in(recorded() / "log.csv");
    std::ofstream o(cut);
    std::string line;
    for (int i = 0; i < 1001 && std::getline(in, line); ++i) o << line << '\n';
  }
  const fs::path out = work_dir() / "cut";
  const RunResult r = run_testbed("run " + replay_args(cut, out));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("demo: completed after 8.00 s sim time (1000 cycles"));
  const auto m = read_json(out / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "completed");
  EXPECT_THAT(
      m["outcome"]["message"].get<std::string>(),
      HasSubstr("end of the recording: " + cut.string() + " ends at t = 8.000 s (1000 rows)"));
  EXPECT_EQ(m["run"]["cycles"], 1000);
}

TEST_F(ReplayRun, ADamagedRecordingIsBadInputNamingItsFileAndLine) {
  // Line 500 loses its last field, as a log cut by a full disk or a bad copy would.
  const fs::path damaged = work_dir() / "damaged.csv";
  {
    std::ifstream in(recorded() / "log.csv");
    std::ofstream o(damaged);
    int n = 0;
    for (std::string line; std::getline(in, line);) {
      if (++n == 500) line = line.substr(0, line.rfind(','));
      o << line << '\n';
    }
  }
  const RunResult r = run_testbed("run " + replay_args(damaged, work_dir() / "damaged"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("devices.arm.replay.log: " + damaged.string() +
                                  ":500: 42 fields, the header has 43 columns"));
}

// The scenario without its world: section (sim only: an error with a replayed arm).
fs::path without_world(const std::string& scenario_file, const fs::path& out) {
  std::ifstream in(scenario_file);
  std::ofstream o(out);
  bool in_world = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != ' ' && line[0] != '#') in_world = line.rfind("world:", 0) == 0;
    if (!in_world) o << line << '\n';
  }
  return out;
}

TEST_F(ReplayRun, AForceTaskReplayedGetsTheRecordedPhasesForcesAndCommands) {
  // The IRB120's force step recorded in sim; replayed with the plate (its loop sensor) and the
  // wrist from the recording, the tool force on mock (the force tasks log none).
  const fs::path rec = work_dir() / "force_recorded";
  RunResult r = run_testbed("run " + scenario("irb120_force_step.yaml") + " --no-render --out " +
                            rec.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const fs::path file = without_world(scenario("irb120_force_step.yaml"),
                                      work_dir() / "irb120_force_step_replayed.yaml");
  const fs::path out = work_dir() / "force_replayed";
  r = run_testbed("run " + file.string() + " --no-render --out " + out.string() +
                  " --set devices.arm.backend=replay --set devices.arm.replay.log=" +
                  (rec / "log.csv").string() +
                  " --set devices.plate.backend=replay --set devices.wrist.backend=replay"
                  " --set devices.tool_force.backend=mock");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto a = read_json(rec / "metrics.json");
  const auto b = read_json(out / "metrics.json");
  // The force task's last cycle ends the run before its row is logged: the replay ends at the
  // recording's last row, one cycle earlier.
  EXPECT_EQ(b["run"]["cycles"].get<long>(), a["run"]["cycles"].get<long>() - 1);
  EXPECT_THAT(b["outcome"]["message"].get<std::string>(), HasSubstr("end of the recording"));
  ASSERT_EQ(b["run"]["phases"].size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(b["run"]["phases"][i]["name"], a["run"]["phases"][i]["name"]);
    EXPECT_NEAR(b["run"]["phases"][i]["t_start_s"].get<double>(),
                a["run"]["phases"][i]["t_start_s"].get<double>(), 1e-12);
  }
  const auto& fa = a["force_control"];
  const auto& fb = b["force_control"];
  for (const char* k : {"force_max_measured_N", "t_contact_s", "t_control_start_s", "tare_offset_N",
                        "approach_travel_mm"}) {
    EXPECT_EQ(fb[k], fa[k]) << k;
  }
  EXPECT_NEAR(fb["force_max_measured_N"].get<double>(), 5.24, 0.1);  // a 5 N step
  for (const char* k :
       {"overshoot_percent", "peak_force_N", "rise_time_10_90_s", "steady_state_error_N"}) {
    EXPECT_EQ(fb["step_measured"][k], fa["step_measured"][k]) << k;
  }
  EXPECT_FALSE(fb.contains("force_max_true_N") && !fb["force_max_true_N"].is_null());
  // The log: the measured forces bit for bit, the commands to the last bits of the flange
  // pose, which the force log does not hold (the cell's kinematics of the recorded joints).
  const auto la = read_csv(rec / "log.csv");
  const auto lb = read_csv(out / "log.csv");
  ASSERT_EQ(lb.size(), la.size());
  for (size_t c = 0; c < la[0].size(); ++c) {
    const std::string& name = la[0][c];
    const bool exact = name == "t_s" || name == "phase" || name == "force_measured_N" ||
                       name == "plate_force_N" || name == "force_ref_N";
    if (!exact && name.rfind("q_cmd_", 0) != 0) continue;
    for (size_t row = 1; row < la.size(); ++row) {
      if (exact) {
        ASSERT_EQ(lb[row][c], la[row][c]) << name << " line " << row + 1;
      } else {
        ASSERT_NEAR(std::stod(lb[row][c]), std::stod(la[row][c]), 1e-12)
            << name << " line " << row + 1;
      }
    }
  }
}

TEST(ReplayCommandLine, AReplayedSensorNeedsTheReplayedArm) {
  const RunResult r =
      run_testbed("validate " + scenario("demo.yaml") + " --set devices.tool_force.backend=replay");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("devices.tool_force.backend: a replayed tool_force reads the "
                                  "arm's recording: it needs devices.arm.backend: replay"));
}

TEST(ReplayCommandLine, BackendsListsReplayWithItsKeys) {
  const RunResult r = run_testbed("backends");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("\nreplay\n  A recorded run's log.csv played back"));
  EXPECT_THAT(r.output, HasSubstr("  section devices.<device>.replay: (defaults)\n"
                                  "    log: \"\"\n    real_time: false\n    column: \"\"\n"));
}

}  // namespace
}  // namespace testbed::app_test
