// The IRB120 force-control task end to end through the testbed binary: the step scenario's
// settled force and contact height, the force limit's retract, the no-surface stop, the RLS
// stiffness against the series springs of the model, determinism, bad input, LQG and MPC.
// Heights and stiffnesses come from the MuJoCo model itself, not from the run's metrics.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <thread>
#include <vector>

#include "sim/world.h"
#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

constexpr double kReferenceN = 5.0;  // scenarios/irb120_force_step.yaml: step 0 -> 5 N
constexpr double kRetractM = 0.02;   // task.force.retract_m (default)

// log.csv as numbers, by column name ("nan" parses as NaN).
struct Log {
  std::map<std::string, size_t> column;
  std::vector<std::vector<double>> rows;
  double at(size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
  double last(const std::string& name) const { return at(rows.size() - 1, name); }
};

Log read_log(const fs::path& file) {
  std::istringstream in(read_file(file));
  Log log;
  std::string line, cell;
  std::getline(in, line);
  std::istringstream header(line);
  for (size_t i = 0; std::getline(header, cell, ','); ++i) log.column[cell] = i;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> row;
    while (std::getline(fields, cell, ',')) row.push_back(std::strtod(cell.c_str(), nullptr));
    log.rows.push_back(row);
  }
  return log;
}

struct ForceRun {
  RunResult result;
  nlohmann::json metrics;
  Log log;
};

ForceRun run_step(const std::string& test_name, const std::string& args = "") {
  const fs::path dir = out_dir(test_name);
  ForceRun r;
  r.result = run_testbed("run " + scenario("irb120_force_step.yaml") + " --no-render " + args +
                         " --out " + dir.string());
  if (fs::exists(dir / "metrics.json")) r.metrics = read_json(dir / "metrics.json");
  if (fs::exists(dir / "log.csv")) r.log = read_log(dir / "log.csv");
  return r;
}

constexpr double kForceControlPhase = 3.0, kRetractPhase = 4.0;

// Mean true force over the last `window_s` of the force_control phase.
double settled_true_force_N(const Log& log, double window_s = 0.5) {
  double t_end = -1.0;
  for (size_t i = 0; i < log.rows.size(); ++i) {
    if (log.at(i, "phase") == kForceControlPhase) t_end = log.at(i, "t_s");
  }
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < log.rows.size(); ++i) {
    if (log.at(i, "phase") == kForceControlPhase && log.at(i, "t_s") > t_end - window_s) {
      sum += log.at(i, "force_true_N");
      ++n;
    }
  }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

size_t row_at(const Log& log, double t_s) {
  for (size_t i = 0; i < log.rows.size(); ++i) {
    if (std::abs(log.at(i, "t_s") - t_s) < 1e-6) return i;
  }
  ADD_FAILURE() << "no log row at t = " << t_s;
  return 0;
}

size_t first_row_in_phase(const Log& log, double phase) {
  for (size_t i = 0; i < log.rows.size(); ++i) {
    if (log.at(i, "phase") == phase) return i;
  }
  ADD_FAILURE() << "no log row in phase " << phase;
  return 0;
}

sim::World irb120_world() {
  sim::World world(std::string(TESTBED_MODELS_DIR) + "/irb120_fingerprint.xml");
  world.reset();  // qpos0: the plate's load cell at q = 0 (its weight is in springref)
  return world;
}

// The fingerprint pad nearest (in x, y) to a point in the robot's base frame: its top height
// (m, base frame) and the horizontal distance from the point to its centre.
struct Pad {
  double top_z_m = 0.0;
  double xy_distance_m = 0.0;
  double half_size_m = 0.0;
};

Pad pad_under(double x_base_m, double y_base_m) {
  const sim::World world = irb120_world();
  const Eigen::Vector3d p_W_base = world.site_pose_W("base").translation();
  Pad best{0.0, std::numeric_limits<double>::infinity(), 0.0};
  for (const char* name : {"fp_pad_0", "fp_pad_1"}) {
    const int g = world.id(mjOBJ_GEOM, name);
    const mjtNum* p = world.data()->geom_xpos + 3 * g;
    const double d = std::hypot(p[0] - p_W_base.x() - x_base_m, p[1] - p_W_base.y() - y_base_m);
    if (d < best.xy_distance_m) {
      best = {p[2] + world.model()->geom_size[3 * g + 2] - p_W_base.z(), d,
              world.model()->geom_size[3 * g]};
    }
  }
  return best;
}

TEST(ForceRun, PidStepSettlesAtFiveNewtonsOnThePad) {
  const ForceRun r = run_step("force_pid");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  EXPECT_EQ(r.metrics["outcome"]["status"], "completed");
  EXPECT_EQ(r.metrics["force_control"]["controller"], "pid");
  const double settled_N = settled_true_force_N(r.log);
  RecordProperty("settled_true_force_N", std::to_string(settled_N));
  EXPECT_NEAR(settled_N, kReferenceN, 0.02 * kReferenceN);

  // The approach stopped on the pad's top face (the plate at rest, from the model's geoms).
  const size_t contact = row_at(r.log, r.metrics["force_control"]["t_contact_s"].get<double>());
  const Pad pad = pad_under(r.log.at(contact, "tip_x_m"), r.log.at(contact, "tip_y_m"));
  RecordProperty("contact_tip_z_m", std::to_string(r.log.at(contact, "tip_z_m")));
  RecordProperty("pad_top_z_m", std::to_string(pad.top_z_m));
  EXPECT_LT(pad.xy_distance_m, pad.half_size_m);  // on the pad, not beside it
  EXPECT_NEAR(r.log.at(contact, "tip_z_m"), pad.top_z_m, 1e-3);
  // Before the approach the tip was well above the pad: the search really travelled.
  EXPECT_GT(r.log.at(0, "tip_z_m") - pad.top_z_m, 0.01);
}

// P = 0.1 (m/s)/N closes the loop with gain K dt P = 1818 * 0.02 * 0.1 = 3.6 over one sample of
// delay: unstable. A velocity limit of 0.25 m/s lets the oscillation grow past the 20 N limit
// (at the scenario's 0.05 m/s it saturates into a ~9 N limit cycle).
constexpr const char* kUnstable =
    "--set force_controller.pid.p=0.1 --set force_controller.max_velocity_m_s=0.25";

TEST(ForceRun, UnstableGainsTripTheForceLimitAndRetract) {
  const ForceRun r = run_step("force_unstable", kUnstable);
  EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
  EXPECT_NE(r.result.output.find("safety stop (tool_force)"), std::string::npos);
  ASSERT_FALSE(r.log.rows.empty());
  EXPECT_EQ(r.metrics["outcome"]["status"], "safety_stop");
  EXPECT_EQ(r.metrics["outcome"]["safety_check"], "tool_force");
  EXPECT_GT(r.metrics["force_control"]["force_max_measured_N"].get<double>(), 20.0);

  // Retracted: the probe is off the plate (its load cell back at rest) ...
  EXPECT_EQ(r.log.last("phase"), kRetractPhase);
  EXPECT_NEAR(r.log.last("force_true_N"), 0.0, 1e-3);
  // ... at least retract_m back along the (vertical) tool axis from where the limit tripped ...
  const size_t trip = first_row_in_phase(r.log, kRetractPhase);
  const double tip_end_z = r.log.last("tip_z_m");
  RecordProperty("retract_from_trip_mm",
                 std::to_string(1e3 * (tip_end_z - r.log.at(trip, "tip_z_m"))));
  EXPECT_GT(tip_end_z - r.log.at(trip, "tip_z_m"), kRetractM - 0.5e-3);
  // ... and clear of the pad.
  const Pad pad = pad_under(r.log.last("tip_x_m"), r.log.last("tip_y_m"));
  RecordProperty("end_above_pad_mm", std::to_string(1e3 * (tip_end_z - pad.top_z_m)));
  EXPECT_GT(tip_end_z - pad.top_z_m, 0.005);
}

// A force stop must leave the tool off the surface: retract_m above where it touched, not only
// retract_m back from where the limit tripped (which is deeper by F / k, here ~3 mm).
TEST(ForceRun, ForceStopEndsRetractMAboveTheContact) {
  const ForceRun r = run_step("force_stop_short_retract",
                              "--set force_controller.pid.p=0.1 --set safety.max_tool_force_N=8 "
                              "--set task.force.retract_m=0.002");
  EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
  EXPECT_EQ(r.metrics["outcome"]["safety_check"], "tool_force");
  ASSERT_FALSE(r.log.rows.empty());
  const size_t contact = row_at(r.log, r.metrics["force_control"]["t_contact_s"].get<double>());
  RecordProperty("end_above_contact_mm",
                 std::to_string(1e3 * (r.log.last("tip_z_m") - r.log.at(contact, "tip_z_m"))));
  RecordProperty("end_true_force_N", std::to_string(r.log.last("force_true_N")));
  EXPECT_GE(r.log.last("tip_z_m") - r.log.at(contact, "tip_z_m"), 0.002 - 0.1e-3);
  EXPECT_NEAR(r.log.last("force_true_N"), 0.0, 0.05);  // the probe is off the plate
}

TEST(ForceRun, CtrlCWhilePressingLiftsTheProbeThenStops) {
  // A step held for an hour: interrupted while pressing, the safe stop lifts the probe off the
  // sensor before it ends (exit 130), with the log on disk.
  const fs::path dir = out_dir("force_sigint");
  const std::string cmd = std::string(TESTBED_BINARY) + " run " +
                          scenario("irb120_force_step.yaml") +
                          " --no-render --set task.force.control_s=3600 --set duration_s=4000"
                          " --out " +
                          dir.string() + " > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  int pid = 0;
  ASSERT_EQ(fscanf(p, "%d", &pid), 1);
  pclose(p);
  // At ~50x real time the probe is on the plate after ~0.1 s of wall time; the log is flushed
  // every 100 rows, so wait for rows of the force_control phase (3) to show.
  bool pressing = false;
  for (int i = 0; i < 200 && !pressing; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (fs::exists(dir / "log.csv")) {
      const Log partial = read_log(dir / "log.csv");
      pressing = !partial.rows.empty() && partial.rows.back().size() == partial.column.size() &&
                 partial.last("phase") == 3.0;
    }
  }
  ASSERT_TRUE(pressing);
  ASSERT_EQ(kill(pid, SIGINT), 0);
  for (int i = 0; i < 200 && !fs::exists(dir / "metrics.json"); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  ASSERT_TRUE(fs::exists(dir / "metrics.json"));
  const nlohmann::json m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["outcome"]["status"], "interrupted");
  const Log log = read_log(dir / "log.csv");
  ASSERT_FALSE(log.rows.empty());
  const size_t contact = row_at(log, m["force_control"]["t_contact_s"].get<double>());
  EXPECT_EQ(log.last("phase"), 4.0);                 // it ended retracting
  EXPECT_NEAR(log.last("force_true_N"), 0.0, 0.05);  // off the plate
  EXPECT_GE(log.last("tip_z_m") - log.at(contact, "tip_z_m"), kRetractM - 1e-3);
}

TEST(ForceRun, NoSurfaceWithinTheApproachTravelIsASafetyStop) {
  // The pad is ~30 mm below the start: 5 mm of search finds nothing.
  const ForceRun r = run_step("force_no_surface", "--set task.force.approach_max_travel_m=0.005");
  EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
  EXPECT_EQ(r.metrics["outcome"]["status"], "safety_stop");
  EXPECT_EQ(r.metrics["outcome"]["safety_check"], "no_surface");
  ASSERT_FALSE(r.log.rows.empty());
  EXPECT_NEAR(r.log.at(0, "tip_z_m") - r.log.last("tip_z_m"), 0.005, 0.5e-3);
  EXPECT_NEAR(r.log.last("force_true_N"), 0.0, 1e-9);  // never touched
}

TEST(ForceRun, ImpedanceRlsEstimatesTheSeriesStiffness) {
  const ForceRun r = run_step("force_rls", "--set force_controller.type=impedance_rls");
  ASSERT_EQ(r.result.exit_code, 0) << r.result.output;
  // Probe and plate springs in series, from the model's joints.
  const sim::World world = irb120_world();
  const double k_probe = world.model()->jnt_stiffness[world.id(mjOBJ_JOINT, "probe_rubber")];
  const double k_plate = world.model()->jnt_stiffness[world.id(mjOBJ_JOINT, "plate_load_cell")];
  ASSERT_EQ(k_probe, 2000.0);
  ASSERT_EQ(k_plate, 20000.0);
  const double k_series = 1.0 / (1.0 / k_probe + 1.0 / k_plate);  // 1818.18 N/m
  const double estimate = r.metrics["force_control"]["rls"]["stiffness_estimate_N_m"].get<double>();
  RecordProperty("rls_stiffness_N_m", std::to_string(estimate));
  EXPECT_NEAR(estimate, k_series, 0.05 * k_series);
  EXPECT_NEAR(settled_true_force_N(r.log), kReferenceN, 0.05 * kReferenceN);
}

TEST(ForceRun, SameScenarioAndSeedGiveTheSameLogBitForBit) {
  const fs::path a = out_dir("force_det_a"), b = out_dir("force_det_b"), c = out_dir("force_det_c");
  const std::string run = "run " + scenario("irb120_force_step.yaml") + " --no-render ";
  ASSERT_EQ(run_testbed(run + "--seed 3 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run_testbed(run + "--seed 3 --out " + b.string()).exit_code, 0);
  ASSERT_EQ(run_testbed(run + "--seed 4 --out " + c.string()).exit_code, 0);
  const std::string log_a = read_file(a / "log.csv");
  EXPECT_GT(log_a.size(), 50000u);
  EXPECT_EQ(log_a, read_file(b / "log.csv"));
  EXPECT_NE(log_a, read_file(c / "log.csv"));  // the seed drives the sensor noise
}

void expect_bad_input(const std::string& set, const std::string& message,
                      const std::string& test_name) {
  const fs::path dir = out_dir(test_name);
  const RunResult r = run_testbed("run " + scenario("irb120_force_step.yaml") +
                                  " --no-render --set " + set + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "a bad run must not leave outputs";
}

TEST(ForceRun, BadInputNamesTheKey) {
  expect_bad_input("task.force.reference.high_N=25",
                   "task.force.reference.high_N: 25 N is not below the force limit "
                   "safety.max_tool_force_N = 20 N",
                   "force_bad_high");
  expect_bad_input("world.sensors.plate.moving_average_window=-1",
                   "world.sensors.plate.moving_average_window: must be >= 1, got -1",
                   "force_bad_window");
  expect_bad_input("world.sensors.plate.sample_rate_hz=5000",
                   "world.sensors.plate.sample_rate_hz: 5000 Hz is above the physics rate 1000 Hz",
                   "force_bad_rate");
  expect_bad_input("cell=ur5_draw",
                   "task.type: force_control is the IRB120 probing task (cell: irb120_fingerprint)",
                   "force_bad_cell");
}

TEST(ForceRun, LqgAndMpcSettleAtFiveNewtons) {
  for (const char* type : {"lqg", "mpc"}) {
    const ForceRun r =
        run_step(std::string("force_") + type, std::string("--set force_controller.type=") + type);
    ASSERT_EQ(r.result.exit_code, 0) << type << ": " << r.result.output;
    EXPECT_EQ(r.metrics["force_control"]["controller"], type);
    const double settled_N = settled_true_force_N(r.log);
    RecordProperty(std::string(type) + "_settled_true_force_N", std::to_string(settled_N));
    EXPECT_NEAR(settled_N, kReferenceN, 0.05 * kReferenceN) << type;
  }
}

}  // namespace
}  // namespace testbed::app_test
