// Each safety check stops a motion with its own name and the values; nominal input passes.
#include <gtest/gtest.h>

#include "tasks/safety_monitor.h"

namespace testbed::tasks {
namespace {

struct Fixture {
  kinematics::RobotSpec robot = kinematics::ur5_spec();
  SafetyMonitor monitor{scenario::SafetyConfig{}, robot, /*surface z*/ 0.002, /*travel*/ 0.006};
  SafetyInputs nominal() const {
    SafetyInputs in;
    in.t_s = 1.5;
    in.q_measured_rad = Eigen::VectorXd::Zero(6);
    in.q_command_rad = Eigen::VectorXd::Zero(6);
    in.qd_command_rad_s = Eigen::VectorXd::Zero(6);
    in.p_tip_measured_base_m = {0.45, 0.0, 0.0};
    in.p_tip_commanded_base_m = {0.45, 0.0, 0.0};
    in.tool_force_N = 2.0;
    return in;
  }
  std::string fails(const SafetyInputs& in) const {
    const auto v = monitor.check(in);
    return v ? v->check + ": " + v->message : "";
  }
};

TEST(SafetyMonitor, NominalInputPasses) {
  Fixture f;
  EXPECT_EQ(f.fails(f.nominal()), "");
}

TEST(SafetyMonitor, JointWindow) {
  Fixture f;
  SafetyInputs in = f.nominal();
  in.q_command_rad[2] = M_PI - 0.005;  // within 0.01 rad of the elbow's limit
  EXPECT_EQ(f.fails(in).rfind("joint_limit: elbow_joint at 3.1366 rad", 0), 0u) << f.fails(in);
  in = f.nominal();
  in.q_measured_rad[0] = -7.0;
  EXPECT_EQ(f.fails(in).rfind("joint_limit: shoulder_pan_joint", 0), 0u);
}

TEST(SafetyMonitor, SpeedLimit) {
  Fixture f;
  SafetyInputs in = f.nominal();
  in.qd_command_rad_s[4] = 3.2;
  EXPECT_EQ(f.fails(in), "speed_limit: wrist_2_joint commanded 3.200 rad/s, limit 3.142 rad/s");
}

TEST(SafetyMonitor, ToolForce) {
  Fixture f;
  SafetyInputs in = f.nominal();
  in.tool_force_N = 20.5;
  EXPECT_EQ(f.fails(in), "tool_force: tool force 20.50 N over the limit 20.00 N");
}

TEST(SafetyMonitor, TrackingError) {
  Fixture f;
  SafetyInputs in = f.nominal();
  in.p_tip_measured_base_m.x() += 0.011;
  EXPECT_EQ(f.fails(in),
            "tracking_error: tip 11.00 mm from its commanded position, limit 10.00 mm");
}

TEST(SafetyMonitor, Singularity) {
  Fixture f;
  SafetyInputs in = f.nominal();
  in.jacobian_determinant = -5e-5;
  EXPECT_EQ(f.fails(in), "singularity: |det J| = 5e-05 below the tolerance 0.0001");
  in.jacobian_determinant = 2e-4;
  EXPECT_EQ(f.fails(in), "");
}

TEST(SafetyMonitor, ScenarioJointWindowNarrowsTheLimits) {
  scenario::SafetyConfig c;
  c.joint_window_min_rad = {-1, -1, -1, -1, -1, -1};
  c.joint_window_max_rad = {1, 1, 1, 1, 1, 1};
  const SafetyMonitor monitor(c, kinematics::ur5_spec(), 0.002, 0.006);
  Fixture f;
  SafetyInputs in = f.nominal();
  in.q_measured_rad[3] = 1.0;  // inside the robot's limits, outside the window
  const auto v = monitor.check(in);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->check, "joint_limit");
  EXPECT_NE(v->message.find("wrist_1_joint at 1.0000 rad, allowed [-0.9900, 0.9900]"),
            std::string::npos)
      << v->message;
}

TEST(SafetyMonitor, BelowTheSurface) {
  Fixture f;
  SafetyInputs in = f.nominal();
  // Surface at 2 mm, travel 6 mm: the rest tip may go down to -4 mm.
  in.p_tip_commanded_base_m.z() = -0.0041;
  in.p_tip_measured_base_m.z() = -0.0041;
  EXPECT_EQ(f.fails(in).rfind("below_surface: measured tip 6.10 mm below the surface", 0), 0u)
      << f.fails(in);
  in.p_tip_measured_base_m.z() = -0.0039;
  in.p_tip_commanded_base_m.z() = -0.0039;
  EXPECT_EQ(f.fails(in), "");
}

}  // namespace
}  // namespace testbed::tasks
