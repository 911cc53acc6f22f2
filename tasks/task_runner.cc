#include "tasks/task_runner.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "tasks/phase_executor.h"

namespace testbed::tasks {

namespace {

void append(std::vector<double>& row, const Eigen::VectorXd& v) {
  row.insert(row.end(), v.data(), v.data() + v.size());
}
void append(std::vector<double>& row, const Eigen::Vector3d& v) {
  row.insert(row.end(), {v.x(), v.y(), v.z()});
}
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

// How long after a pen-down starts (the reference at the pressed depth) the pen may take to
// touch: the arm's servo lags the reference by a few cycles.
constexpr double kContactSearchS = 0.25;

// The motion plan, one cycle at a time: phases run back to back (a phase of zero length takes
// no cycle), each cycle's command from the phase executor.
class MotionPlanRun final : public CyclePlan {
 public:
  MotionPlanRun(kinematics::RobotSpec robot, tool::ToolModel tool,
                std::unique_ptr<controllers::PoseTracker> tracker, const MotionPlan& plan,
                tool::InkRecorder* ink, std::optional<ContactCheck> contact_check,
                RunMetrics& metrics)
      : robot_(std::move(robot)),
        tool_(std::move(tool)),
        tracker_(std::move(tracker)),
        ink_(ink),
        contact_check_(contact_check),
        metrics_(metrics),
        plan_(plan) {}

  std::vector<std::string> log_columns() const override {
    std::vector<std::string> c{"t_s", "phase"};
    for (const char* what : {"q_{}_rad", "qd_{}_rad_s", "q_cmd_{}_rad", "qd_cmd_{}_rad_s"}) {
      for (const auto& j : robot_.joint_names) c.push_back(fmt::format(fmt::runtime(what), j));
    }
    for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("tool0_{}_m", a));
    for (const char* a : {"rx", "ry", "rz"}) c.push_back(fmt::format("tool0_{}_rad", a));
    for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("tip_{}_m", a));
    for (const char* a : {"x", "y", "z"}) c.push_back(fmt::format("tip_ref_{}_m", a));
    c.insert(c.end(), {"pos_error_mm", "rot_error_deg", "det_J", "tool_force_N", "pen_down"});
    return c;
  }

  std::optional<RunEnd> begin(hal::Rig&, const hal::ArmState& state, double t_s) override {
    q_cmd_ = state.q_rad;
    expected_end_ = t_s + plan_.expected_duration_s;
    executor_.emplace(robot_, tool_, *tracker_, 0.3);
    return start_phases_from(0, t_s);
  }

  CycleStep step(const CycleInput& in) override {
    CycleStep out;
    const double t_phase = in.t_s - t0_;
    if (auto end = check_contact(in)) {
      out.end = std::move(end);
      return out;
    }
    step_ = executor_->step(t_phase, in.dt_s);
    if (step_.status != controllers::TrackerStatus::ok) {
      SafetyViolation v{
          step_.status == controllers::TrackerStatus::singular ? "singularity" : "no_ik_solution",
          in.t_s, step_.message};
      std::string message = fmt::format("safety stop ({}) at t={:.3f} s: {} controller: {}",
                                        v.check, in.t_s, tracker_->name(), step_.message);
      out.end = RunEnd{RunStatus::safety_stop, std::move(message), std::move(v)};
      return out;
    }
    if (auto end = check_pen_down(in)) {
      out.end = std::move(end);
      return out;
    }
    q_cmd_ = step_.q_cmd_rad;
    out.command = {step_.q_cmd_rad, step_.qd_cmd_rad_s};
    out.checked_force_N = in.tool_force_N();
    return out;
  }

  void record(const CycleInput& in, const CycleStep& step, std::vector<double>& row) override {
    const hal::ArmState& state = *in.arm;
    const Phase& phase = plan_.phases[phase_index_];
    const double tool_force_N = in.tool_force_N();
    RunMetrics& m = metrics_;
    const Eigen::Isometry3d X_base_tip_rest = state.X_base_tool0 * tool_.X_tool0_tip;
    // Errors are of the measured tip (at rest) against the reference.
    const double pos_error_m =
        (X_base_tip_rest.translation() - step_.X_base_tip_ref.translation()).norm();
    const double rot_error_rad =
        Eigen::AngleAxisd(step_.X_base_tip_ref.linear().transpose() * X_base_tip_rest.linear())
            .angle();
    ++m.cycles;
    m.tool_force_max_N = std::max(m.tool_force_max_N, tool_force_N);
    if (phase.kind == Phase::Kind::tool_path) {
      m.path_position_error_max_m = std::max(m.path_position_error_max_m, pos_error_m);
      m.path_rotation_error_max_rad = std::max(m.path_rotation_error_max_rad, rot_error_rad);
      p_tip_last_m_ = X_base_tip_rest.translation();
    }
    if (step_.pen_down) {
      const double e =
          (X_base_tip_rest.translation() - step_.X_base_tip_ref.translation()).head<2>().norm();
      m.draw_tracking_error_max_m = std::max(m.draw_tracking_error_max_m, e);
      m.draw_tracking_error_rms_m += e * e;
      m.tool_force_mean_drawing_N += tool_force_N;
      ++m.draw_samples;
    }
    const Eigen::Vector3d p_tip = tool_.tip_position_base(state.X_base_tool0, tool_force_N);
    if (ink_) ink_->add(in.t_s, p_tip, tool_force_N);
    if (m.cycles % in.log_every_n_cycles != 0) return;
    row.push_back(in.t_s);
    row.push_back(static_cast<double>(phase_index_));
    append(row, state.q_rad);
    append(row, state.qd_rad_s);
    append(row, step.command.q_rad);
    append(row, step.command.qd_rad_s);
    append(row, Eigen::Vector3d(state.X_base_tool0.translation()));
    append(row, rotation_vector(state.X_base_tool0.linear()));
    append(row, p_tip);
    append(row, Eigen::Vector3d(step_.X_base_tip_ref.translation()));
    row.insert(row.end(), {pos_error_m * 1e3, rot_error_rad * 180.0 / M_PI,
                           step.jacobian_determinant, tool_force_N, step_.pen_down ? 1.0 : 0.0});
  }

  std::optional<RunEnd> on_stop_request(const CycleInput& in) override {
    return RunEnd{RunStatus::interrupted, fmt::format("interrupted at t={:.3f} s", in.t_s), {}};
  }

  std::optional<RunEnd> after_cycle(const CycleInput& in) override {
    if (in.t_s - t0_ < executor_->duration_s() - 1e-9) return std::nullopt;
    end_phase(in.t_s);
    return start_phases_from(phase_index_ + 1, in.t_s);
  }

  double expected_end_s() const override { return expected_end_; }

  void finish(const RunOutcome& outcome) override {
    RunMetrics& m = metrics_;
    if (!m.phases.empty()) m.phases.back().t_end_s = outcome.t_end_s;
    m.t_end_s = outcome.t_end_s;
    if (m.draw_samples > 0) {
      m.draw_tracking_error_rms_m =
          std::sqrt(m.draw_tracking_error_rms_m / static_cast<double>(m.draw_samples));
      m.tool_force_mean_drawing_N /= static_cast<double>(m.draw_samples);
    }
    if (ink_) ink_->flush();
  }

 private:
  // Starts phase `index` at time t, passing over phases that take no time; the plan's end when
  // none is left.
  std::optional<RunEnd> start_phases_from(size_t index, double t_s) {
    for (phase_index_ = index; phase_index_ < plan_.phases.size(); ++phase_index_) {
      const Phase& phase = plan_.phases[phase_index_];
      t0_ = t_s;
      metrics_.phases.push_back({phase.name, t_s, t_s});
      executor_->start(phase, q_cmd_);
      if (phase.kind == Phase::Kind::joint_move) expected_end_ += executor_->duration_s();
      p_tip_last_m_.setZero();
      if (0.0 < executor_->duration_s() - 1e-9) return std::nullopt;
      end_phase(t_s);
    }
    return finished();
  }

  void end_phase(double t_s) {
    const Phase& phase = plan_.phases[phase_index_];
    if (phase.kind == Phase::Kind::tool_path) {
      // Seed 1 reports each controller's final positional error (in cm): the tip at the end of
      // the path against the path's last waypoint.
      metrics_.path_final_position_error_m =
          (p_tip_last_m_ - phase.waypoints.back().X_base_tool.translation()).norm();
    }
    metrics_.phases.back().t_end_s = t_s;
  }

  // The whole plan ran. A drawing that left no ink did not happen, whatever the motion did.
  RunEnd finished() const {
    if (contact_check_ && ink_ && plans_ink() && ink_->samples().empty()) {
      return {RunStatus::safety_stop, "the drawing left no ink: the pen never pressed on the paper",
              SafetyViolation{"no_ink", metrics_.t_end_s, "no ink on the paper"}};
    }
    return {RunStatus::completed, "completed", {}};
  }

  bool plans_ink() const {
    for (const Phase& p : plan_.phases) {
      for (const auto& w : p.waypoints) {
        if (w.pen_down) return true;
      }
    }
    return false;
  }

  // Touching the paper: where the pen first touched after being in the air (the tip at rest,
  // from the measured flange), and whether that is where the paper should be.
  std::optional<RunEnd> check_contact(const CycleInput& in) {
    if (!contact_check_) return std::nullopt;
    const ContactCheck& c = *contact_check_;
    const double z_tip_m = (in.arm->X_base_tool0 * tool_.X_tool0_tip).translation().z();
    lowest_tip_z_m_ = std::min(lowest_tip_z_m_, z_tip_m);
    const bool touching = in.tool_force_N() > c.contact_threshold_N;
    if (touching && !touching_) {
      touch_z_m_ = z_tip_m;
      if (std::abs(z_tip_m - c.paper_height_base_m) > c.height_tolerance_m) {
        return contact_stop(
            in.t_s,
            fmt::format("the pen touched at z = {:.1f} mm (its tip at rest, from the "
                        "tool geometry in tool.tip_offset_m); the paper should be at z = "
                        "{:.1f} mm (paper.center_m), tolerance {:.1f} mm",
                        z_tip_m * 1e3, c.paper_height_base_m * 1e3, c.height_tolerance_m * 1e3));
      }
    }
    touching_ = touching;
    return std::nullopt;
  }

  // At each pen-down the pen must be on the paper within the search time.
  std::optional<RunEnd> check_pen_down(const CycleInput& in) {
    if (!contact_check_) return std::nullopt;
    const ContactCheck& c = *contact_check_;
    if (step_.pen_down && !pen_down_) {
      pen_down_since_s_ = in.t_s;
      pen_down_confirmed_ = false;
    }
    pen_down_ = step_.pen_down;
    if (!pen_down_ || pen_down_confirmed_) return std::nullopt;
    if (touching_) {
      pen_down_confirmed_ = true;
      ++metrics_.pen_downs_checked;
      metrics_.contact_height_error_max_m = std::max(metrics_.contact_height_error_max_m,
                                                     std::abs(touch_z_m_ - c.paper_height_base_m));
      return std::nullopt;
    }
    if (in.t_s - pen_down_since_s_ >= kContactSearchS - 1e-9) {
      return contact_stop(
          in.t_s,
          fmt::format("pen-down without contact: the tip (at rest, from the tool geometry in "
                      "tool.tip_offset_m) went down to z = {:.1f} mm and the pen felt nothing "
                      "(tool force <= {} N); the paper should be at z = {:.1f} mm "
                      "(paper.center_m)",
                      lowest_tip_z_m_ * 1e3, c.contact_threshold_N, c.paper_height_base_m * 1e3));
    }
    return std::nullopt;
  }

  static RunEnd contact_stop(double t_s, std::string message) {
    std::string full = fmt::format("safety stop (contact) at t={:.3f} s: {}", t_s, message);
    return {RunStatus::safety_stop, std::move(full), SafetyViolation{"contact", t_s, message}};
  }

  kinematics::RobotSpec robot_;
  tool::ToolModel tool_;
  std::unique_ptr<controllers::PoseTracker> tracker_;
  tool::InkRecorder* ink_;
  std::optional<ContactCheck> contact_check_;
  RunMetrics& metrics_;
  const MotionPlan& plan_;
  std::optional<PhaseExecutor> executor_;
  size_t phase_index_ = 0;
  double t0_ = 0.0;
  double expected_end_ = 0.0;
  Eigen::VectorXd q_cmd_;
  Eigen::Vector3d p_tip_last_m_ = Eigen::Vector3d::Zero();
  PhaseStep step_;
  // Contact check state.
  bool touching_ = false;
  double touch_z_m_ = 0.0;
  double lowest_tip_z_m_ = std::numeric_limits<double>::infinity();
  bool pen_down_ = false, pen_down_confirmed_ = false;
  double pen_down_since_s_ = 0.0;
};

}  // namespace

std::unique_ptr<CyclePlan> make_motion_plan_run(kinematics::RobotSpec robot, tool::ToolModel tool,
                                                std::unique_ptr<controllers::PoseTracker> tracker,
                                                const MotionPlan& plan, tool::InkRecorder* ink,
                                                std::optional<ContactCheck> contact_check,
                                                RunMetrics& metrics) {
  return std::make_unique<MotionPlanRun>(std::move(robot), std::move(tool), std::move(tracker),
                                         plan, ink, contact_check, metrics);
}

}  // namespace testbed::tasks
