#pragma once
// A tool path through waypoints joined by straight segments. Consecutive segments form a run
// that starts and ends at rest with quintic time scaling over its arc length; a run ends at
// every waypoint that stops (the default), so corners are drawn sharp. A waypoint with
// pass_through set is crossed at speed instead (a smooth curve drawn as a fine polyline).
// Orientation is interpolated by slerp along each segment. Output: the desired pose and twist
// (base frame) at a time.
#include <Eigen/Geometry>
#include <limits>
#include <optional>
#include <vector>

#include "controllers/differential_ik.h"
#include "controllers/time_scaling.h"

namespace testbed::controllers {

struct PathWaypoint {
  Eigen::Isometry3d X_base_tool;
  double max_speed_m_s;  // cruise-speed limit on the segment that ENDS at this waypoint
  bool pen_down;         // true when the segment ending here is drawn (for logging)
  // Cross this waypoint without stopping: the run goes on into the next segment. Ignored on the
  // last waypoint (a path ends at rest).
  bool pass_through = false;
};

struct PathLimits {
  double max_angular_speed_rad_s = 1.0;
  // Peak linear acceleration of a run (the quintic's peak is 10/sqrt(3) L/T^2). Infinite: speed
  // limits alone set the durations.
  double max_acceleration_m_s2 = std::numeric_limits<double>::infinity();
  // Runs of more than one segment cruise at their speed between smooth ramps (CruiseProfile;
  // needs a finite acceleration) instead of one quintic over the whole run.
  bool cruise = false;
};

class CartesianPath {
 public:
  // waypoints[0] is the start; each further waypoint adds one segment.
  explicit CartesianPath(std::vector<PathWaypoint> waypoints, double max_angular_speed_rad_s = 1.0);
  CartesianPath(std::vector<PathWaypoint> waypoints, const PathLimits& limits);

  double duration_s() const { return run_end_s_.empty() ? 0.0 : run_end_s_.back(); }
  ToolReference at(double t_s) const;
  // Index of the segment active at t (0-based), or -1 after the end.
  int segment_at(double t_s) const;
  const std::vector<PathWaypoint>& waypoints() const { return waypoints_; }
  // Number of runs (moves from rest to rest).
  int run_count() const { return static_cast<int>(run_end_s_.size()); }

 private:
  struct Where {
    int segment = -1;    // -1: after the end
    double s = 0.0;      // progress along that segment, 0..1
    double ds_dt = 0.0;  // 1/s
  };
  Where locate(double t_s) const;

  std::vector<PathWaypoint> waypoints_;
  // Per segment: arc length from the start of its run to its start and its own length, and the
  // run it belongs to. Per run: end time, first segment, total length (m) or angle (rad).
  std::vector<double> segment_start_in_run_, segment_length_;
  std::vector<double> run_end_s_, run_length_;
  std::vector<int> run_first_segment_;
  std::vector<bool> run_by_angle_;  // a pure rotation: progress measured by angle
  std::vector<std::optional<CruiseProfile>> run_cruise_;
};

}  // namespace testbed::controllers
