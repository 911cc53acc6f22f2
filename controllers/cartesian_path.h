#pragma once
// A tool path through waypoints joined by straight segments, each run with quintic time
// scaling (stop at every corner, so corners are drawn sharp). Orientation is interpolated by
// slerp. Output: the desired pose and twist (base frame) at a time.
#include <Eigen/Geometry>
#include <vector>

#include "controllers/differential_ik.h"

namespace testbed::controllers {

struct PathWaypoint {
  Eigen::Isometry3d X_base_tool;
  double max_speed_m_s;  // cruise-speed limit on the segment that ENDS at this waypoint
  bool pen_down;         // true when the segment ending here is drawn (for logging)
};

class CartesianPath {
 public:
  // waypoints[0] is the start; each further waypoint adds one segment.
  explicit CartesianPath(std::vector<PathWaypoint> waypoints, double max_angular_speed_rad_s = 1.0);

  double duration_s() const { return segment_end_s_.empty() ? 0.0 : segment_end_s_.back(); }
  ToolReference at(double t_s) const;
  // Index of the segment active at t (0-based), or -1 after the end.
  int segment_at(double t_s) const;
  const std::vector<PathWaypoint>& waypoints() const { return waypoints_; }

 private:
  std::vector<PathWaypoint> waypoints_;
  std::vector<double> segment_end_s_;
};

}  // namespace testbed::controllers
