#include "controllers/cartesian_path.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "controllers/time_scaling.h"

namespace testbed::controllers {

namespace {

double rotation_angle(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(b.linear() * a.linear().transpose()).angle();
}

}  // namespace

CartesianPath::CartesianPath(std::vector<PathWaypoint> waypoints, double max_angular_speed_rad_s)
    : CartesianPath(std::move(waypoints), PathLimits{max_angular_speed_rad_s}) {}

CartesianPath::CartesianPath(std::vector<PathWaypoint> waypoints, const PathLimits& limits)
    : waypoints_(std::move(waypoints)) {
  if (waypoints_.size() < 2) throw std::invalid_argument("CartesianPath: needs >= 2 waypoints");
  const size_t segments = waypoints_.size() - 1;
  double t = 0.0;
  size_t first = 0;
  while (first < segments) {
    // A run: segments first..last, ending at a stopping waypoint or the path's end.
    size_t last = first;
    while (last + 1 < segments && waypoints_[last + 1].pass_through) ++last;
    double length = 0.0, angle = 0.0, min_speed = std::numeric_limits<double>::infinity();
    for (size_t i = first; i <= last; ++i) {
      const PathWaypoint& end = waypoints_[i + 1];
      if (!(end.max_speed_m_s > 0.0)) {
        throw std::invalid_argument("CartesianPath: waypoint speeds must be > 0");
      }
      const double l =
          (end.X_base_tool.translation() - waypoints_[i].X_base_tool.translation()).norm();
      segment_start_in_run_.push_back(length);
      segment_length_.push_back(l);
      length += l;
      angle += rotation_angle(waypoints_[i].X_base_tool, end.X_base_tool);
      min_speed = std::min(min_speed, end.max_speed_m_s);
    }
    // A run without translation (a turn in place) is timed and interpolated by its angle.
    const bool by_angle = length < 1e-12;
    if (by_angle) {
      double a = 0.0;
      for (size_t i = first; i <= last; ++i) {
        segment_start_in_run_[i] = a;
        segment_length_[i] =
            rotation_angle(waypoints_[i].X_base_tool, waypoints_[i + 1].X_base_tool);
        a += segment_length_[i];
      }
    }
    std::optional<CruiseProfile> cruise;
    if (limits.cruise && last > first && !by_angle && std::isfinite(limits.max_acceleration_m_s2)) {
      cruise.emplace(length, min_speed, limits.max_acceleration_m_s2);
      t += std::max(cruise->duration_s, quintic_duration_s(angle, limits.max_angular_speed_rad_s));
    } else {
      t += std::max(quintic_duration_s(length, min_speed, limits.max_acceleration_m_s2),
                    quintic_duration_s(angle, limits.max_angular_speed_rad_s));
    }
    run_cruise_.push_back(cruise);
    run_end_s_.push_back(t);
    run_length_.push_back(by_angle ? angle : length);
    run_first_segment_.push_back(static_cast<int>(first));
    run_by_angle_.push_back(by_angle);
    first = last + 1;
  }
}

CartesianPath::Where CartesianPath::locate(double t_s) const {
  // Binary searches: drawings have thousands of segments and this runs every control cycle.
  const auto run_it = std::upper_bound(run_end_s_.begin(), run_end_s_.end(), t_s);
  if (run_it == run_end_s_.end()) return {};
  const auto run = static_cast<size_t>(run_it - run_end_s_.begin());
  const double t0 = run == 0 ? 0.0 : run_end_s_[run - 1];
  Scaling sc = quintic_scaling(t_s - t0, run_end_s_[run] - t0);
  double along = sc.s * run_length_[run];
  if (run_cruise_[run]) {
    // Cruising runs: distance and speed from the profile (if the rotation took longer, the
    // profile ends early and the run waits at its end).
    double speed = 0.0;
    run_cruise_[run]->at(t_s - t0, along, speed);
    sc.ds_dt = speed / run_length_[run];
  }
  // The run's segments are contiguous; pick the last one starting at or before `along`.
  const auto first = static_cast<size_t>(run_first_segment_[run]);
  const size_t end = run + 1 < run_first_segment_.size()
                         ? static_cast<size_t>(run_first_segment_[run + 1])
                         : segment_length_.size();
  if (end - first == 1) {
    // One segment (every waypoint stops): its progress is the run's, exactly.
    return {static_cast<int>(first), sc.s, sc.ds_dt};
  }
  const auto seg_it =
      std::upper_bound(segment_start_in_run_.begin() + static_cast<long>(first),
                       segment_start_in_run_.begin() + static_cast<long>(end), along);
  size_t seg = static_cast<size_t>(seg_it - segment_start_in_run_.begin());
  seg = seg > first ? seg - 1 : first;
  // Skip zero-length segments (a pen lowering in place is not one: it has length).
  while (seg + 1 < end && segment_length_[seg] <= 0.0) ++seg;
  const double l = segment_length_[seg];
  Where w;
  w.segment = static_cast<int>(seg);
  if (l > 0.0) {
    w.s = std::clamp((along - segment_start_in_run_[seg]) / l, 0.0, 1.0);
    w.ds_dt = sc.ds_dt * run_length_[run] / l;
  } else {
    w.s = sc.s;
    w.ds_dt = sc.ds_dt;
  }
  return w;
}

int CartesianPath::segment_at(double t_s) const { return locate(t_s).segment; }

ToolReference CartesianPath::at(double t_s) const {
  const Where w = locate(t_s);
  if (w.segment < 0) {
    ToolReference end;
    end.X_base_tool = waypoints_.back().X_base_tool;
    return end;
  }
  const auto& a = waypoints_[static_cast<size_t>(w.segment)].X_base_tool;
  const auto& b = waypoints_[static_cast<size_t>(w.segment) + 1].X_base_tool;
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  const Eigen::Vector3d dp = b.translation() - a.translation();
  const Eigen::AngleAxisd dR(b.linear() * a.linear().transpose());

  ToolReference ref;
  ref.X_base_tool.setIdentity();
  ref.X_base_tool.translation() = a.translation() + w.s * dp;
  ref.X_base_tool.linear() = qa.slerp(w.s, qb).toRotationMatrix();
  ref.V_base_tool.head<3>() = w.ds_dt * dp;
  ref.V_base_tool.tail<3>() = w.ds_dt * dR.angle() * dR.axis();
  return ref;
}

}  // namespace testbed::controllers
