#include "tasks/image_plan.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "controllers/time_scaling.h"
#include "drawing/pen_joins.h"
#include "kinematics/ur5_ik.h"

namespace testbed::tasks {

namespace {

using drawing::PaperStroke;

// The pen-down stretches of a tour: strokes the pen joins without lifting are one chain.
std::vector<PaperStroke> pen_down_chains(const drawing::DrawingPlan& d, const drawing::Tour& tour,
                                         double join_cutoff_m) {
  const std::vector<bool> down =
      drawing::pen_stays_down(d.strokes, tour, d.ink_mask, d.placement, join_cutoff_m);
  std::vector<PaperStroke> chains;
  for (size_t k = 0; k < tour.size(); ++k) {
    PaperStroke s = d.strokes[static_cast<size_t>(tour[k].stroke)];
    if (tour[k].reversed) std::reverse(s.begin(), s.end());
    if (!down[k] || chains.empty()) chains.emplace_back();
    PaperStroke& c = chains.back();
    for (const Eigen::Vector2d& p : s) {
      // Repeated points would be zero-length segments with no direction for the corner test.
      if (c.empty() || (p - c.back()).norm() > 1e-9) c.push_back(p);
    }
  }
  return chains;
}

// The turn at p[i] between the segments before and after it, degrees.
double turn_deg(const PaperStroke& p, size_t i) {
  const Eigen::Vector2d a = p[i] - p[i - 1], b = p[i + 1] - p[i];
  const double c = a.dot(b) / (a.norm() * b.norm());
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / std::numbers::pi;
}

struct PathBuilder {
  const scenario::ImageConfig& cfg;
  Eigen::Isometry3d X_base_paper;
  Eigen::Matrix3d R_down;

  // Pen-down chains cruise at the drawing speed; every move within the acceleration limit.
  controllers::PathLimits limits() const {
    return controllers::PathLimits{1.0, cfg.max_acceleration_m_s2, true};
  }

  Eigen::Isometry3d at(const Eigen::Vector2d& p, double height_m) const {
    return pose(R_down, X_base_paper * Eigen::Vector3d(p.x(), p.y(), height_m));
  }

  std::vector<controllers::PathWaypoint> waypoints(const std::vector<PaperStroke>& chains,
                                                   const Eigen::Isometry3d& X_base_home) const {
    const double press = -cfg.compression_m, draw = cfg.draw_speed_m_s;
    std::vector<controllers::PathWaypoint> wp;
    wp.push_back({X_base_home, cfg.travel_speed_m_s, false});
    for (const PaperStroke& c : chains) {
      wp.push_back({at(c.front(), cfg.lift_m), cfg.travel_speed_m_s, false});  // transfer
      wp.push_back({at(c.front(), press), draw, false});                       // pen down
      for (size_t i = 1; i < c.size(); ++i) {
        // Smooth parts of a line are crossed at speed; the pen stops at sharp corners.
        const bool pass = i + 1 < c.size() && turn_deg(c, i) < cfg.corner_angle_deg;
        wp.push_back({at(c[i], press), draw, true, pass});
      }
      wp.push_back({at(c.back(), cfg.lift_m), draw, false});  // lift
    }
    wp.push_back({X_base_home, cfg.travel_speed_m_s, false});
    return wp;
  }

  double duration_s(const std::vector<PaperStroke>& chains, const Eigen::Isometry3d& X_home) const {
    return controllers::CartesianPath(waypoints(chains, X_home), limits()).duration_s();
  }
};

drawing::DrawingOptions drawing_options(const scenario::ImageConfig& c) {
  drawing::DrawingOptions o;
  o.width_m = c.width_m;
  o.center_on_paper_m = {c.center_on_paper_m[0], c.center_on_paper_m[1]};
  o.threshold = c.threshold;
  o.invert = c.invert;
  o.min_speck_area_m2 = c.min_speck_area_mm2 * 1e-6;
  o.thinning = drawing::thinning_from_name(c.thinning);
  o.spur_length_m = c.spur_length_mm * 1e-3;
  o.simplify_tolerance_m = c.simplify_tolerance_mm * 1e-3;
  o.join_cutoff_m = c.join_cutoff_mm * 1e-3;
  o.max_join_turn_deg = c.max_join_turn_deg;
  o.tour.time_limit_s = c.tour_time_limit_s;
  // A lift and a lowering (each a rest-to-rest move over lift + compression at the drawing
  // speed) priced as the pen-up travel that takes as long at the travel speed.
  const double h = c.lift_m + c.compression_m;
  const double one_move_s =
      controllers::quintic_duration_s(h, c.draw_speed_m_s, c.max_acceleration_m_s2);
  o.lift_cost_m = 2.0 * one_move_s * c.travel_speed_m_s * 8.0 / 15.0;
  return o;
}

}  // namespace

MotionPlan plan_draw_image(const scenario::Scenario& s, const kinematics::RobotSpec& robot,
                           const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad,
                           const std::filesystem::path& image_file) {
  const scenario::ImageConfig& cfg = s.task.image;
  const Eigen::Isometry3d X_base_paper = paper_pose_base(s.paper);
  const Eigen::Isometry3d X_base_home = robot.chain.tool_pose(home_q_rad, tool.X_tool0_tip);
  // The pen starts above the paper point under the home pose.
  const Eigen::Vector2d start = (X_base_paper.inverse() * X_base_home.translation()).head<2>();

  auto target = std::make_shared<ImageTarget>();
  target->image_file = image_file;
  target->drawing =
      drawing::plan_drawing(drawing::load_grey_image(image_file, cfg.max_megapixels * 1e6),
                            drawing_options(cfg), {s.paper.size_m[0], s.paper.size_m[1]}, start);
  const drawing::DrawingPlan& d = target->drawing;
  const PathBuilder builder{cfg, X_base_paper, pen_down_orientation(X_base_home.linear())};
  const double cutoff = cfg.join_cutoff_mm * 1e-3;
  const std::vector<PaperStroke> chains = pen_down_chains(d, d.tour, cutoff);
  target->pen_down_chains = static_cast<int>(chains.size());

  // Every point the pen goes to must be reachable with the pen perpendicular to the paper.
  const kinematics::Ur5Ik ik;
  const Eigen::Isometry3d X_tip_tool0 = tool.X_tool0_tip.inverse();
  for (const PaperStroke& c : chains) {
    for (const Eigen::Vector2d& p : c) {
      for (const double h : {-cfg.compression_m, cfg.lift_m}) {
        if (ik.solve(builder.at(p, h) * X_tip_tool0, home_q_rad).solutions().empty()) {
          throw std::invalid_argument(fmt::format(
              "image: the point ({:.1f}, {:.1f}) mm on the paper is out of the robot's reach",
              p.x() * 1e3, p.y() * 1e3));
        }
      }
    }
  }

  const std::vector<controllers::PathWaypoint> wp = builder.waypoints(chains, X_base_home);
  target->path_s_final = controllers::CartesianPath(wp, builder.limits()).duration_s();
  target->path_s_input = builder.duration_s(pen_down_chains(d, d.tour_input, cutoff), X_base_home);
  target->path_s_greedy =
      builder.duration_s(pen_down_chains(d, d.tour_greedy, cutoff), X_base_home);

  MotionPlan plan;
  Phase draw{"draw_image", Phase::Kind::tool_path, {}, wp, 0.0};
  draw.path_limits = builder.limits();
  plan.phases = {{"move_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0},
                 draw,
                 {"return_home", Phase::Kind::joint_move, home_q_rad, {}, 0.0},
                 {"settle", Phase::Kind::hold, {}, {}, 0.5}};
  plan.expected_duration_s = target->path_s_final + 0.5;
  plan.image = std::move(target);
  return plan;
}

}  // namespace testbed::tasks
