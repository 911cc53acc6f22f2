// The control loop on the mock backend (a perfect servo): the square is tracked exactly, the
// loop's timing is consistent (measured = last command = reference now), and every way a run
// ends goes through the safe stop.
#include <gtest/gtest.h>

#include <fstream>

#include "hal/mock/mock_backend.h"
#include "tasks/motion_plan.h"
#include "tasks/task_runner.h"
#include "tasks/tracker_factory.h"
#include "tests/ur5_draw_home.h"

namespace testbed::tasks {
namespace {

Eigen::VectorXd home() { return test_data::ur5_draw_home_q_rad(); }

struct Fixture {
  scenario::Scenario s;
  kinematics::RobotSpec robot = kinematics::ur5_spec();
  tool::ToolModel tool = tool::ToolModel::from(s.tool);
  hal::mock::MockRig mock = hal::mock::make_mock_rig(
      {robot.joint_names, robot.q_min_rad, robot.q_max_rad, robot.max_joint_speed_rad_s}, home(),
      0.008);
  Fixture() {
    mock.arm->set_tool_pose_source(
        [chain = robot.chain](const Eigen::VectorXd& q) { return chain.flange_pose(q); });
  }
  // The motion plan on the one control loop (run_plan), its record in `metrics`.
  RunOutcome run(const MotionPlan& plan, const RunOptions& options) {
    metrics = {};
    const std::unique_ptr<CyclePlan> cycles = make_motion_plan_run(
        robot, tool, make_pose_tracker(s, robot, tool), plan, nullptr, std::nullopt, metrics);
    LoopStats stats;
    return run_plan(*mock.rig, robot, tool.X_tool0_tip,
                    SafetyMonitor(s.safety, robot, s.paper.center_m[2], s.tool.travel_m), *cycles,
                    options, stats);
  }
  RunMetrics metrics;
};

TEST(TaskRunner, DrawsTheSquareOnAPerfectServoWithoutTrackingError) {
  Fixture f;
  const MotionPlan plan = plan_draw_square(f.s, f.robot, f.tool, home());
  const RunOutcome out = f.run(plan, {});
  ASSERT_EQ(out.status, RunStatus::completed) << out.message;
  const RunMetrics& m = f.metrics;
  EXPECT_GT(m.draw_samples, 1000);
  // Measured tip (the previous command) against the reference for now: only the integration
  // error of the differential IK remains.
  EXPECT_LT(m.draw_tracking_error_max_m, 1e-5);
  EXPECT_EQ(m.phases.size(), 4u);
  EXPECT_NEAR(out.t_end_s, plan.expected_duration_s, 0.05);
  EXPECT_EQ(f.mock.arm->state(), hal::LifecycleState::inactive);  // safe stop at the end
  hal::ArmState s;
  f.mock.arm->read(s);
  EXPECT_LT((s.q_rad - home()).cwiseAbs().maxCoeff(), 1e-6);  // back home
}

TEST(TaskRunner, ForceOverTheLimitIsASafetyStop) {
  Fixture f;
  f.mock.tool_force->set_force({0, 0, 25.0});
  const RunOutcome out = f.run(plan_draw_square(f.s, f.robot, f.tool, home()), {});
  EXPECT_EQ(out.status, RunStatus::safety_stop);
  ASSERT_TRUE(out.violation);
  EXPECT_EQ(out.violation->check, "tool_force");
  EXPECT_NE(out.message.find("tool force 25.00 N over the limit 20.00 N"), std::string::npos);
  EXPECT_EQ(f.mock.arm->state(), hal::LifecycleState::inactive);
}

TEST(TaskRunner, StopRequestInterruptsAndTheLogKeepsEveryCycle) {
  Fixture f;
  std::atomic<bool> stop{false};
  RunOptions options;
  options.stop_requested = &stop;
  options.log_csv = std::filesystem::temp_directory_path() / "task_runner_test_log.csv";
  options.progress = [&stop](double t, double) {
    if (t > 0.5) stop.store(true);
  };
  const RunOutcome out = f.run(plan_draw_square(f.s, f.robot, f.tool, home()), options);
  EXPECT_EQ(out.status, RunStatus::interrupted);
  EXPECT_NEAR(out.t_end_s, 0.512, 0.009);  // the cycle after 0.5 s, plus the stop's hold tick
  std::ifstream log(options.log_csv);
  int lines = 0;
  for (std::string line; std::getline(log, line);) ++lines;
  EXPECT_EQ(lines, f.metrics.cycles + 1);  // header + one row per cycle
  EXPECT_EQ(f.mock.arm->state(), hal::LifecycleState::inactive);
  std::filesystem::remove(options.log_csv);
}

TEST(TaskRunner, DurationCapStopsARunThatTakesTooLong) {
  Fixture f;
  RunOptions options;
  options.duration_cap_s = 1.0;
  const RunOutcome out = f.run(plan_draw_square(f.s, f.robot, f.tool, home()), options);
  EXPECT_EQ(out.status, RunStatus::safety_stop);
  EXPECT_NE(out.message.find("duration_s (1 s) reached"), std::string::npos) << out.message;
}

TEST(MotionPlan, SquareOffThePaperIsRejectedBeforeMotion) {
  Fixture f;
  f.s.task.square.center_on_paper_m = {0.14, 0.0};
  EXPECT_THROW(plan_draw_square(f.s, f.robot, f.tool, home()), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::tasks
