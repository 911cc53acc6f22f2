#include "controllers/cartesian_path.h"

#include <stdexcept>

#include "controllers/time_scaling.h"

namespace testbed::controllers {

CartesianPath::CartesianPath(std::vector<PathWaypoint> waypoints, double max_angular_speed_rad_s)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.size() < 2) throw std::invalid_argument("CartesianPath: needs >= 2 waypoints");
  double t = 0.0;
  for (size_t i = 1; i < waypoints_.size(); ++i) {
    const auto& a = waypoints_[i - 1].X_base_tool;
    const auto& b = waypoints_[i].X_base_tool;
    if (!(waypoints_[i].max_speed_m_s > 0.0)) {
      throw std::invalid_argument("CartesianPath: waypoint speeds must be > 0");
    }
    const double length = (b.translation() - a.translation()).norm();
    const double angle = Eigen::AngleAxisd(b.linear() * a.linear().transpose()).angle();
    t += std::max(quintic_duration_s(length, waypoints_[i].max_speed_m_s),
                  quintic_duration_s(angle, max_angular_speed_rad_s));
    segment_end_s_.push_back(t);
  }
}

int CartesianPath::segment_at(double t_s) const {
  for (size_t i = 0; i < segment_end_s_.size(); ++i) {
    if (t_s < segment_end_s_[i]) return static_cast<int>(i);
  }
  return -1;
}

ToolReference CartesianPath::at(double t_s) const {
  int seg = segment_at(t_s);
  if (seg < 0) {
    ToolReference end;
    end.X_base_tool = waypoints_.back().X_base_tool;
    return end;
  }
  const double t0 = seg == 0 ? 0.0 : segment_end_s_[static_cast<size_t>(seg) - 1];
  const double T = segment_end_s_[static_cast<size_t>(seg)] - t0;
  const Scaling sc = quintic_scaling(t_s - t0, T);
  const auto& a = waypoints_[static_cast<size_t>(seg)].X_base_tool;
  const auto& b = waypoints_[static_cast<size_t>(seg) + 1].X_base_tool;
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  const Eigen::Vector3d dp = b.translation() - a.translation();
  const Eigen::AngleAxisd dR(b.linear() * a.linear().transpose());

  ToolReference ref;
  ref.X_base_tool.setIdentity();
  ref.X_base_tool.translation() = a.translation() + sc.s * dp;
  ref.X_base_tool.linear() = qa.slerp(sc.s, qb).toRotationMatrix();
  ref.V_base_tool.head<3>() = sc.ds_dt * dp;
  ref.V_base_tool.tail<3>() = sc.ds_dt * dR.angle() * dR.axis();
  return ref;
}

}  // namespace testbed::controllers
