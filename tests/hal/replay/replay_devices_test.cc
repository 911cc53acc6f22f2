// The replay backend's devices on small recordings: the clock steps row by row in the
// recording's time, the arm reports the recorded state and ignores commands, a sensor reads its
// column, the end of the recording ends the run cleanly, and the real-time clock plays the rows
// at their recorded times.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "hal/replay/replay_backend.h"
#include "hal/replay/replay_devices.h"
#include "hal/rig.h"

namespace testbed::hal::replay {
namespace {

using ::testing::HasSubstr;

// In a folder of the test's own (ctest runs the cases in parallel processes).
std::filesystem::path write_log(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("testbed_replay_devices_test_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

ReplayContext two_joint_cell(double period_s = 0.01) {
  ReplayContext c;
  c.arm_info.joint_names = {"a", "b"};
  c.arm_info.q_min_rad = Eigen::Vector2d(-3, -3);
  c.arm_info.q_max_rad = Eigen::Vector2d(3, 3);
  c.arm_info.max_joint_speed_rad_s = Eigen::Vector2d(1, 1);
  // A made-up kinematics: the flange 1 m out along x, raised by joint a.
  c.flange_pose = [](const Eigen::VectorXd& q) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(1.0, 0.0, q[0]);
    return X;
  };
  c.control_period_s = period_s;
  c.scenario_dir = std::filesystem::temp_directory_path();
  return c;
}

// Three rows 10 ms apart, with the flange pose (a quarter turn about z) and a tool force.
const char* kPoseLog =
    "t_s,q_a_rad,q_b_rad,qd_a_rad_s,qd_b_rad_s,tool0_x_m,tool0_y_m,tool0_z_m,tool0_rx_rad,"
    "tool0_ry_rad,tool0_rz_rad,tool_force_N\n"
    "0.01,0.1,0.2,1,2,0.4,0.5,0.6,0,0,1.5707963267948966,0\n"
    "0.020000000000000004,0.11,0.22,1.5,2.5,0.4,0.5,0.61,0,0,1.5707963267948966,1.25\n"
    "0.03,0.12,0.24,1,2,0.4,0.5,0.62,0,0,0,2.5\n";

struct ReplayRig {
  ReplayArmParts parts;
  std::shared_ptr<ForceSensor> tool_force;
  std::unique_ptr<Rig> rig;
};

// The tool force only for a recording that has one (tool_force_N).
ReplayRig make_rig(const std::filesystem::path& log, bool real_time = false,
                   bool tool_force = false) {
  ReplayBackendConfig arm_config;
  arm_config.log = log.string();
  arm_config.real_time = real_time;
  ReplayRig r;
  r.parts = make_replay_arm(arm_config, two_joint_cell());
  if (tool_force) r.tool_force = make_replay_force_sensor("tool_force", {}, r.parts.clock);
  r.rig = std::make_unique<Rig>(r.parts.clock, r.parts.arm, r.tool_force);
  return r;
}

TEST(ReplayBackend, PlaysTheRecordedStatesInTheRecordingsTime) {
  ReplayRig r = make_rig(write_log("pose.csv", kPoseLog), false, true);
  ASSERT_TRUE(r.rig->start());
  ArmState s;
  ForceReading f;
  // Before the first tick: where the recording starts, one period before its first row.
  ASSERT_TRUE(r.parts.arm->read(s));
  EXPECT_EQ(s.q_rad, Eigen::Vector2d(0.1, 0.2));
  EXPECT_DOUBLE_EQ(r.parts.clock->time_s(), 0.0);
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  EXPECT_EQ(r.parts.clock->time_s(), 0.01);
  EXPECT_EQ(r.parts.clock->dt_s(), 0.01);
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  EXPECT_EQ(r.parts.clock->time_s(), 0.020000000000000004);
  // A sim's summed times are its period exactly (its loop saw that dt).
  EXPECT_EQ(r.parts.clock->dt_s(), 0.01);
  ASSERT_TRUE(r.parts.arm->read(s));
  EXPECT_EQ(s.q_rad, Eigen::Vector2d(0.11, 0.22));
  EXPECT_EQ(s.qd_rad_s, Eigen::Vector2d(1.5, 2.5));
  EXPECT_EQ(s.X_base_tool0.translation(), Eigen::Vector3d(0.4, 0.5, 0.61));
  // The rotation vector (0, 0, pi/2): x of the flange along y of the base.
  EXPECT_TRUE((s.X_base_tool0.linear() * Eigen::Vector3d::UnitX())
                  .isApprox(Eigen::Vector3d::UnitY(), 1e-15));
  ASSERT_TRUE(r.tool_force->read(f));
  EXPECT_EQ(f.force_N, Eigen::Vector3d(0, 0, 1.25));
  EXPECT_EQ(f.t_s, 0.020000000000000004);
  EXPECT_EQ(r.parts.clock->missed_ticks(), 0);
}

TEST(ReplayBackend, CommandsAreAcceptedAndIgnoredWhileActive) {
  ReplayRig r = make_rig(write_log("pose.csv", kPoseLog), false, true);
  const ArmCommand far{Eigen::Vector2d(2.9, -2.9), Eigen::Vector2d::Zero()};
  EXPECT_EQ(r.parts.arm->write(far).kind, ErrorKind::refused);  // not active yet
  ASSERT_TRUE(r.rig->start());
  ASSERT_TRUE(r.parts.arm->write(far));
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  ArmState s;
  ASSERT_TRUE(r.parts.arm->read(s));
  EXPECT_EQ(s.q_rad, Eigen::Vector2d(0.1, 0.2));  // the recording, not the command
  EXPECT_EQ(std::static_pointer_cast<ReplayArm>(r.parts.arm)->commands_ignored(), 1);
}

TEST(ReplayBackend, TheEndOfTheRecordingIsReportedAndTheRigStopsCleanly) {
  ReplayRig r = make_rig(write_log("pose.csv", kPoseLog), false, true);
  ASSERT_TRUE(r.rig->start());
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(r.parts.clock->wait_for_tick());
  const Result end = r.parts.clock->wait_for_tick();
  EXPECT_EQ(end.kind, ErrorKind::end_of_recording);
  EXPECT_THAT(end.message, HasSubstr("pose.csv ends at t = 0.030 s (3 rows)"));
  // The safe stop's hold tick finds the recording over: nothing to hold, no error.
  EXPECT_TRUE(r.rig->stop()) << r.rig->stop().message;
}

TEST(ReplayBackend, WithoutVelocitiesOrPoseTheyComeFromThePositionsAndTheKinematics) {
  ReplayRig r =
      make_rig(write_log("joints.csv", "t_s,q_a_rad,q_b_rad\n0.01,0.1,0\n0.02,0.3,-0.1\n"));
  ASSERT_TRUE(r.rig->start());
  ArmState s;
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  ASSERT_TRUE(r.parts.arm->read(s));
  EXPECT_EQ(s.qd_rad_s, Eigen::Vector2d(0, 0));
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  ASSERT_TRUE(r.parts.arm->read(s));
  EXPECT_NEAR(s.qd_rad_s[0], 0.2 / 0.01, 1e-9);
  EXPECT_NEAR(s.qd_rad_s[1], -0.1 / 0.01, 1e-9);
  EXPECT_EQ(s.X_base_tool0.translation(), Eigen::Vector3d(1.0, 0.0, 0.3));
}

TEST(ReplayBackend, ARecordingsGapsAreCountedAsMissedCycles) {
  // The row for t = 0.02 and 0.03 never came (the recorded loop missed two packets).
  ReplayRig r = make_rig(write_log("gap.csv", "t_s,q_a_rad,q_b_rad\n0.01,0,0\n0.04,0,0\n"));
  ASSERT_TRUE(r.rig->start());
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  EXPECT_NEAR(r.parts.clock->dt_s(), 0.03, 1e-12);
  EXPECT_EQ(r.parts.clock->missed_ticks(), 2);
}

TEST(ReplayBackend, ADamagedRecordingFailsTheArmsConfigureNamingTheLine) {
  ReplayRig r = make_rig(write_log("damaged.csv", "t_s,q_a_rad,q_b_rad\n0.01,0,0\n0.02,0\n"));
  const Result started = r.rig->start();
  EXPECT_EQ(started.kind, ErrorKind::fault);
  EXPECT_THAT(started.message, HasSubstr("damaged.csv:3: 2 fields, the header has 3 columns"));
}

TEST(ReplayBackend, RealTimePlaysTheRowsAtTheirRecordedTimes) {
  std::string text = "t_s,q_a_rad,q_b_rad\n";
  for (int i = 1; i <= 11; ++i) text += std::to_string(0.01 * i) + ",0,0\n";
  ReplayRig r = make_rig(write_log("rt.csv", text), /*real_time=*/true);
  ASSERT_TRUE(r.rig->start());
  EXPECT_TRUE(r.parts.clock->real_time());
  const auto start = std::chrono::steady_clock::now();
  // Every row is played or, on a machine that woke the loop late, counted as missed (the
  // skipping has its own test): ticks until the recording ends, bounded.
  int ticks = 0;
  while (ticks < 20 && r.parts.clock->wait_for_tick()) ++ticks;
  ASSERT_GE(ticks, 2);
  ASSERT_LT(ticks, 20);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(ticks + r.parts.clock->missed_ticks(), 11);
  // Row 0 at once, row 10 at 100 ms; a late wake-up makes it longer, never shorter.
  EXPECT_GE(elapsed_s, 0.099);
  EXPECT_LT(elapsed_s, 2.0);
  EXPECT_NEAR(r.parts.clock->time_s(), 0.11, 1e-12);  // the recording's time, not the wall's
}

TEST(ReplayBackend, RealTimeSkipsTheRowsALateLoopMissed) {
  std::string text = "t_s,q_a_rad,q_b_rad\n";
  for (int i = 1; i <= 30; ++i) text += std::to_string(0.01 * i) + ",0,0\n";
  ReplayRig r = make_rig(write_log("late.csv", text), /*real_time=*/true);
  ASSERT_TRUE(r.rig->start());
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  std::this_thread::sleep_for(std::chrono::milliseconds(55));  // the loop overran
  ASSERT_TRUE(r.parts.clock->wait_for_tick());
  // The row due now (t = 0.06 or later), the ones before it counted as missed.
  EXPECT_GE(r.parts.clock->time_s(), 0.06 - 1e-9);
  EXPECT_GE(r.parts.clock->missed_ticks(), 4);
  EXPECT_EQ(r.parts.clock->missed_ticks(),
            std::lround((r.parts.clock->time_s() - 0.01) / 0.01) - 1);
}

// In real time the clock sleeps through a gap, deaf to Ctrl-C: a recording that paused for more
// than a second is refused there (and plays as fast as possible, where nothing sleeps).
TEST(ReplayChecks, ARealTimeReplayRefusesARecordingThatPaused) {
  std::string text = "t_s,q_a_rad,q_b_rad\n";
  for (int i = 1; i <= 100; ++i) text += std::to_string(0.01 * i) + ",0,0\n";
  text += "100,0,0\n";  // row 101 (line 102): 99 s after the one before
  for (int i = 1; i <= 100; ++i) text += std::to_string(100 + 0.01 * i) + ",0,0\n";
  ReplayBackendConfig arm;
  arm.log = write_log("paused.csv", text).string();
  arm.real_time = true;
  const auto problem = check_replay_device("arm", arm, nullptr, two_joint_cell());
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->key, "devices.arm.replay.real_time");
  EXPECT_THAT(problem->message, HasSubstr("paused.csv:102: a 99 s gap after the row before"));
  arm.real_time = false;
  const auto fast = check_replay_device("arm", arm, nullptr, two_joint_cell());
  // As fast as possible the gap costs nothing; the average spacing (1 s a row here) is still
  // checked against the control period.
  ASSERT_TRUE(fast);
  EXPECT_EQ(fast->key, "control.rate_hz");
}

TEST(ReplayChecks, EachProblemNamesItsKey) {
  const ReplayContext cell = two_joint_cell();
  const auto log = write_log("pose.csv", kPoseLog);
  ReplayBackendConfig arm;
  EXPECT_EQ(check_replay_device("arm", arm, nullptr, cell)->key, "devices.arm.replay.log");
  arm.log = log.string();
  EXPECT_FALSE(check_replay_device("arm", arm, nullptr, cell));
  // Relative to the scenario's folder.
  arm.log = std::filesystem::relative(log, cell.scenario_dir).string();
  EXPECT_FALSE(check_replay_device("arm", arm, nullptr, cell));
  // Recorded at 100 Hz, replayed at 250 Hz.
  const auto rate = check_replay_device("arm", arm, nullptr, two_joint_cell(0.004));
  ASSERT_TRUE(rate);
  EXPECT_EQ(rate->key, "control.rate_hz");
  EXPECT_THAT(rate->message, HasSubstr("a row every 10 ms on average"));

  ReplayBackendConfig sensor;
  EXPECT_EQ(check_replay_device("tool_force", sensor, nullptr, cell)->key,
            "devices.tool_force.backend");
  EXPECT_FALSE(check_replay_device("tool_force", sensor, &arm, cell));
  const auto plate = check_replay_device("plate", sensor, &arm, cell);
  ASSERT_TRUE(plate);
  EXPECT_EQ(plate->key, "devices.plate.replay.column");
  EXPECT_THAT(plate->message, HasSubstr("no column plate_force_N"));
  sensor.column = "tool_force_N";
  EXPECT_FALSE(check_replay_device("plate", sensor, &arm, cell));
  sensor.real_time = true;
  EXPECT_EQ(check_replay_device("plate", sensor, &arm, cell)->key,
            "devices.plate.replay.real_time");
  sensor.real_time = false;
  sensor.log = "other.csv";
  EXPECT_EQ(check_replay_device("plate", sensor, &arm, cell)->key, "devices.plate.replay.log");
  arm.column = "x";
  EXPECT_EQ(check_replay_device("arm", arm, nullptr, cell)->key, "devices.arm.replay.column");
}

}  // namespace
}  // namespace testbed::hal::replay
