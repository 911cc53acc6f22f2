// The image task's robot path: pen-down chains on the paper, transfers at lift height, every
// move within the speed and acceleration limits; and a drawing out of reach is refused.
#include <gtest/gtest.h>

#include "controllers/cartesian_path.h"
#include "kinematics/robots.h"
#include "tasks/image_plan.h"
#include "tests/ur5_draw_home.h"

namespace testbed::tasks {
namespace {

Eigen::VectorXd home() { return test_data::ur5_draw_home_q_rad(); }

scenario::Scenario image_scenario() {
  scenario::Scenario s;
  s.task.type = "draw_image";
  s.task.image.width_m = 0.16;
  return s;
}

const std::filesystem::path kImage = TESTBED_SOURCE_DIR "/scenarios/images/line_drawing.png";

TEST(PlanDrawImage, PenDownOnThePaperTransfersAtLiftHeightWithinTheLimits) {
  const scenario::Scenario s = image_scenario();
  const kinematics::RobotSpec robot = kinematics::ur5_spec();
  const tool::ToolModel tool = tool::ToolModel::from(s.tool);
  const MotionPlan plan = plan_draw_image(s, robot, tool, home(), kImage);
  ASSERT_TRUE(plan.image);
  ASSERT_EQ(plan.phases.size(), 4u);
  const Phase& draw = plan.phases[1];
  const scenario::ImageConfig& c = s.task.image;
  const double paper_z = s.paper.center_m[2];
  int pen_down_segments = 0, lowered = 0;
  for (size_t i = 1; i < draw.waypoints.size(); ++i) {
    const controllers::PathWaypoint& w = draw.waypoints[i];
    const double z = w.X_base_tool.translation().z();
    if (w.pen_down) {
      ++pen_down_segments;
      EXPECT_NEAR(z, paper_z - c.compression_m, 1e-12);
      EXPECT_NEAR(draw.waypoints[i - 1].X_base_tool.translation().z(), paper_z - c.compression_m,
                  1e-12);
      EXPECT_EQ(w.max_speed_m_s, c.draw_speed_m_s);
    } else if (std::abs(z - (paper_z - c.compression_m)) < 1e-12) {
      ++lowered;  // a pen-down move: straight down from lift height
      const Eigen::Vector3d from = draw.waypoints[i - 1].X_base_tool.translation();
      EXPECT_NEAR(from.z(), paper_z + c.lift_m, 1e-12);
      EXPECT_LT((from - w.X_base_tool.translation()).head<2>().norm(), 1e-12);
    }
    // Pen perpendicular to the paper throughout the drawing (tool z down).
    if (i + 1 < draw.waypoints.size()) {
      EXPECT_LT((w.X_base_tool.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-12);
    }
  }
  EXPECT_EQ(lowered, plan.image->pen_down_chains);
  EXPECT_GT(pen_down_segments, 100);
  // Sampled: tip speed within the travel (and, pen down, the drawing) speed; speed changes
  // within the acceleration limit.
  const controllers::CartesianPath path(draw.waypoints, draw.path_limits);
  EXPECT_NEAR(path.duration_s(), plan.image->path_s_final, 1e-9);
  const double dt = 1e-3;
  double prev = 0.0, peak_accel = 0.0;
  for (double t = 0.0; t < path.duration_s(); t += dt) {
    const controllers::ToolReference r = path.at(t);
    const double v = r.V_base_tool.head<3>().norm();
    const int seg = path.segment_at(t);
    ASSERT_GE(seg, 0);
    const bool down = draw.waypoints[static_cast<size_t>(seg) + 1].pen_down;
    EXPECT_LE(v, (down ? c.draw_speed_m_s : c.travel_speed_m_s) * (1 + 1e-9));
    if (t > 0) peak_accel = std::max(peak_accel, std::abs(v - prev) / dt);
    prev = v;
  }
  EXPECT_LE(peak_accel, c.max_acceleration_m_s2 * 1.01);
  // The final tour's path is no slower than greedy's, and much faster than the input order.
  EXPECT_LE(plan.image->path_s_final, plan.image->path_s_greedy);
  EXPECT_LT(plan.image->path_s_final, 0.8 * plan.image->path_s_input);
}

TEST(PlanDrawImage, ADrawingOutOfReachIsRefused) {
  scenario::Scenario s = image_scenario();
  s.paper.center_m = {1.2, 0.0, 0.002};  // the UR5 reaches 0.85 m
  const kinematics::RobotSpec robot = kinematics::ur5_spec();
  try {
    plan_draw_image(s, robot, tool::ToolModel::from(s.tool), home(), kImage);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("out of the robot's reach"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace testbed::tasks
