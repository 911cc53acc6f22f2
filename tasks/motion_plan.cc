#include "tasks/motion_plan.h"

#include <fmt/format.h>

#include <stdexcept>

namespace testbed::tasks {

Eigen::Isometry3d paper_pose_base(const scenario::PaperConfig& paper) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << paper.center_m[0], paper.center_m[1], paper.center_m[2];
  X.linear() = Eigen::AngleAxisd(paper.yaw_rad, Eigen::Vector3d::UnitZ()).matrix();
  return X;
}

Eigen::Matrix3d pen_down_orientation(const Eigen::Matrix3d& R_base_tool_home) {
  const Eigen::Vector3d z(0.0, 0.0, -1.0);
  Eigen::Vector3d x = R_base_tool_home.col(0);
  x.z() = 0.0;
  if (x.norm() < 1e-6) x = R_base_tool_home.col(1).cross(z);
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

Eigen::Isometry3d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

MotionPlan plan_draw_square(const scenario::Scenario& s, const kinematics::RobotSpec& robot,
                            const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad) {
  const scenario::SquareConfig& sq = s.task.square;
  const Eigen::Isometry3d X_base_paper = paper_pose_base(s.paper);
  const Eigen::Isometry3d X_base_home = robot.chain.tool_pose(home_q_rad, tool.X_tool0_tip);
  const Eigen::Matrix3d R_down = pen_down_orientation(X_base_home.linear());

  const double half = sq.side_m / 2.0;
  const Eigen::Vector2d c(sq.center_on_paper_m[0], sq.center_on_paper_m[1]);
  const std::vector<Eigen::Vector2d> corners_paper = {
      c + Eigen::Vector2d(-half, -half), c + Eigen::Vector2d(half, -half),
      c + Eigen::Vector2d(half, half), c + Eigen::Vector2d(-half, half)};
  for (const auto& p : corners_paper) {
    if (std::abs(p.x()) > s.paper.size_m[0] / 2 || std::abs(p.y()) > s.paper.size_m[1] / 2) {
      throw std::invalid_argument(
          fmt::format("task.square: corner ({:.3f}, {:.3f}) m lies off the paper", p.x(), p.y()));
    }
  }
  // Tip targets: on the paper, pressed in by the compression; lifted for transfers.
  const auto on_paper = [&](const Eigen::Vector2d& p, double height_m) {
    return (X_base_paper * Eigen::Vector3d(p.x(), p.y(), height_m)).eval();
  };
  const double press = -sq.compression_m;
  std::vector<controllers::PathWaypoint> wp;
  wp.push_back({X_base_home, sq.travel_speed_m_s, false});
  wp.push_back({pose(R_down, on_paper(corners_paper[0], sq.lift_m)), sq.travel_speed_m_s, false});
  wp.push_back({pose(R_down, on_paper(corners_paper[0], press)), sq.draw_speed_m_s, false});
  for (int i = 1; i <= 4; ++i) {
    wp.push_back({pose(R_down, on_paper(corners_paper[static_cast<size_t>(i % 4)], press)),
                  sq.draw_speed_m_s, true});
  }
  wp.push_back({pose(R_down, on_paper(corners_paper[0], sq.lift_m)), sq.draw_speed_m_s, false});
  wp.push_back({X_base_home, sq.travel_speed_m_s, false});

  MotionPlan plan;
  Phase home{"move_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0};
  Phase draw{"draw_square", Phase::Kind::tool_path, {}, wp, 0.0};
  // The tool path ends at the home pose; a joint move then removes the IK's integration drift
  // (micro-radians) so the run ends exactly on the home joints.
  Phase back{"return_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0};
  Phase settle{"settle", Phase::Kind::hold, {}, {}, 0.5};
  plan.phases = {home, draw, back, settle};
  plan.expected_duration_s = controllers::CartesianPath(wp).duration_s() + settle.hold_s;
  return plan;
}

MotionPlan plan_hold(const scenario::Scenario& s, const Eigen::VectorXd& home_q_rad) {
  MotionPlan plan;
  plan.phases = {{"move_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0},
                 {"hold", Phase::Kind::hold, {}, {}, s.task.hold_s}};
  plan.expected_duration_s = s.task.hold_s;
  return plan;
}

}  // namespace testbed::tasks
