#include "tasks/fingerprint_program.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "controllers/time_scaling.h"
#include "kinematics/irb120_ik.h"

namespace testbed::tasks {

namespace {

using scenario::ScenarioError;

Eigen::Matrix3d rot(const Eigen::Vector3d& axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

// Where the program stands between steps.
enum class Stage { free, above, in_contact, pressing };

class Compiler {
 public:
  Compiler(const scenario::LoadedScenario& loaded, const kinematics::RobotSpec& robot,
           const tool::ToolModel& tool, const Eigen::VectorXd& home_q_rad)
      : loaded_(loaded),
        s_(loaded.scenario),
        cfg_(loaded.scenario.task.fingerprint),
        robot_(robot),
        tool_(tool),
        q_last_(home_q_rad) {
    out_.bench = bench_sensors(cfg_);
    double top_m = -1e9;
    for (const BenchSensor& b : out_.bench)
      top_m = std::max(top_m, b.X_base_window.translation().z());
    transit_z_m_ = top_m + 0.06;
  }

  CompiledProgram run() {
    const std::string path = "task.fingerprint.program";
    if (cfg_.program.empty()) fail(path, "the program has no steps");
    const ExpandedCount count = count_expanded(cfg_.program, 1.0);
    if (count.steps > cfg_.max_program_steps) {
      fail(path, fmt::format("the program expands to {:.4g} steps ({:.4g} presses) after every "
                             "repeat and for_each_sensor, over the limit of {} "
                             "(task.fingerprint.max_program_steps)",
                             count.steps, count.presses, cfg_.max_program_steps));
    }
    expand(cfg_.program, path, -1);
    if (cfg_.gravity_compensation) {
      if (cfg_.sensor != "wrist") {
        fail("task.fingerprint.gravity_compensation",
             "compensates the wrist sensor: sensor: wrist");
      }
      const auto first_approach = std::find_if(
          out_.phases.begin(), out_.phases.end(),
          [](const ProgramPhase& p) { return p.kind == ProgramPhase::Kind::approach; });
      const auto first_calibration = std::find_if(
          out_.phases.begin(), out_.phases.end(),
          [](const ProgramPhase& p) { return p.kind == ProgramPhase::Kind::calibrate; });
      if (first_calibration > first_approach) {
        fail("task.fingerprint.gravity_compensation",
             "needs a calibrate_wrist step before the first approach");
      }
    }
    if (stage_ == Stage::in_contact || stage_ == Stage::pressing) {
      fail(path, fmt::format("the program ends pressing on {}: end it with a release",
                             out_.bench[static_cast<size_t>(sensor_)].name));
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    // The most specific place known: the key itself, else the step, else the program.
    std::string at = key;
    while (!at.empty() && loaded_.sources.where(at) == loaded_.sources.file()) {
      const size_t cut = at.find_last_of(".[");
      at = cut == std::string::npos ? std::string() : at.substr(0, cut);
    }
    throw ScenarioError(at.empty() ? loaded_.sources.file() : loaded_.sources.where(at), key,
                        message);
  }

  int find_sensor(const std::string& name, const std::string& key) const {
    std::vector<std::string> names;
    for (size_t i = 0; i < out_.bench.size(); ++i) {
      if (out_.bench[i].name == name) return static_cast<int>(i);
      names.push_back(out_.bench[i].name);
    }
    fail(key,
         fmt::format("no sensor '{}' on the bench (it has: {})", name, fmt::join(names, ", ")));
  }

  // The joints for a tip pose, closest to the last goal; an error naming the step otherwise.
  Eigen::VectorXd reach(const Eigen::Isometry3d& X_base_tip, const std::string& key,
                        const std::string& what) {
    const Eigen::Isometry3d X_base_tool0 = X_base_tip * tool_.X_tool0_tip.inverse();
    const kinematics::Vector6d q_ref = q_last_.head<6>();
    const auto solutions = ik_.solve(X_base_tool0, q_ref).solutions();
    const auto q = kinematics::closest_solution(solutions, q_ref);
    if (!q) {
      const Eigen::Vector3d p = X_base_tip.translation();
      fail(key, fmt::format("the robot cannot reach {} (tip at [{:.3f}, {:.3f}, {:.3f}] m in the "
                            "base frame)",
                            what, p.x(), p.y(), p.z()));
    }
    return *q;
  }

  void joint_move(const Eigen::Isometry3d& X_base_tip, const std::string& key, int sensor,
                  const std::string& what) {
    ProgramPhase p;
    p.kind = ProgramPhase::Kind::joint_move;
    p.step = key;
    p.sensor = sensor;
    p.X_base_tip_goal = X_base_tip;
    p.q_goal_rad = reach(X_base_tip, key, what);
    q_last_ = p.q_goal_rad;
    out_.phases.push_back(std::move(p));
  }

  void move_to(const scenario::MoveToStep& m, const std::string& key) {
    if (stage_ == Stage::in_contact || stage_ == Stage::pressing) {
      fail(key, "the probe is still on a sensor: release first");
    }
    const int target = find_sensor(m.sensor, key + ".sensor");
    const BenchSensor& b = out_.bench[static_cast<size_t>(target)];
    // Tip frame over the window: z into the surface (the window's normal flipped), tilted about
    // the window's axes and turned about its normal as the step says.
    const Eigen::Matrix3d R_base_tip =
        b.X_base_window.linear() * rot(Eigen::Vector3d::UnitZ(), m.yaw_rad) *
        rot(Eigen::Vector3d::UnitX(), m.tilt_x_rad) * rot(Eigen::Vector3d::UnitY(), m.tilt_y_rad) *
        rot(Eigen::Vector3d::UnitX(), std::numbers::pi);
    Eigen::Isometry3d X_base_tip = Eigen::Isometry3d::Identity();
    X_base_tip.linear() = R_base_tip;
    X_base_tip.translation() =
        b.X_base_window.translation() - R_base_tip.col(2) * cfg_.approach_height_m;
    // Up from the sensor we are at, across at the transit height, down above the next one.
    if (stage_ == Stage::above) {
      Eigen::Isometry3d up = last_tip_;
      up.translation().z() = std::max(up.translation().z(), transit_z_m_);
      joint_move(up, key, sensor_, "the transit height above the last sensor");
    }
    Eigen::Isometry3d over = X_base_tip;
    over.translation().z() = std::max(over.translation().z(), transit_z_m_);
    joint_move(over, key, target, fmt::format("the transit height above {}", b.name));
    joint_move(X_base_tip, key, target, fmt::format("the approach pose above {}", b.name));
    // The pressed pose must be reachable too: the window itself, and the approach's far end.
    reach(pose_along(X_base_tip, cfg_.approach_height_m), key,
          fmt::format("{}'s window with the probe", b.name));
    reach(pose_along(X_base_tip, cfg_.approach_height_m + cfg_.approach_max_travel_m * 0.5), key,
          fmt::format("into {}'s surface as far as the approach may search", b.name));
    last_tip_ = X_base_tip;
    sensor_ = target;
    stage_ = Stage::above;
    offset_window_m_.setZero();
    rotation_tool_rad_.setZero();
  }

  static Eigen::Isometry3d pose_along(const Eigen::Isometry3d& X, double s_m) {
    return X * Eigen::Translation3d(0.0, 0.0, s_m);
  }

  void approach(const scenario::ApproachStep& a, const std::string& key) {
    if (stage_ != Stage::above) fail(key, "approach needs a move_to a sensor first");
    ProgramPhase p;
    p.kind = ProgramPhase::Kind::approach;
    p.step = key;
    p.sensor = sensor_;
    p.speed_m_s = a.speed_m_s > 0.0 ? a.speed_m_s : cfg_.approach_speed_m_s;
    out_.phases.push_back(std::move(p));
    stage_ = Stage::in_contact;
  }

  void press(const scenario::PressStep& pr, const std::string& key) {
    if (stage_ != Stage::in_contact && stage_ != Stage::pressing) {
      fail(key, "press needs an approach (contact) first");
    }
    ProgramPhase p;
    p.kind = ProgramPhase::Kind::press;
    p.step = key;
    p.sensor = sensor_;
    p.force_N = pr.force_N > 0.0 ? pr.force_N : cfg_.force_N;
    const std::string force_key = pr.force_N > 0.0 ? key + ".force_N" : "task.fingerprint.force_N";
    if (p.force_N >= s_.safety.max_tool_force_N) {
      fail(force_key,
           fmt::format("{} N is not below the force limit safety.max_tool_force_N = {} N",
                       p.force_N, s_.safety.max_tool_force_N));
    }
    if (p.force_N <= cfg_.contact_threshold_N) {
      fail(force_key, fmt::format("{} N is not above the contact threshold {} N", p.force_N,
                                  cfg_.contact_threshold_N));
    }
    p.until_capture = pr.until == "capture";
    p.hold_s = pr.hold_s;
    if (p.until_capture == (p.hold_s > 0.0)) {
      fail(key, "give either hold_s (> 0) or until: capture");
    }
    if (p.until_capture) ++out_.captures_expected;
    if (stage_ == Stage::in_contact) ++out_.presses;
    out_.phases.push_back(std::move(p));
    stage_ = Stage::pressing;
  }

  void offset(const scenario::OffsetStep& o, const std::string& key) {
    if (stage_ != Stage::pressing) fail(key, "offset moves the probe while pressing: press first");
    if (o.dz_m != 0.0) {
      fail(key + ".dz_m", "the force sets the depth while pressing: dz_m must be 0");
    }
    const BenchSensor& b = out_.bench[static_cast<size_t>(sensor_)];
    const Eigen::Vector2d next = offset_window_m_ + Eigen::Vector2d(o.dx_m, o.dy_m);
    for (int axis = 0; axis < 2; ++axis) {
      if (std::abs(next[axis]) > b.half_size_m[axis] + 1e-12) {
        const char* k = axis == 0 ? ".dx_m" : ".dy_m";
        fail(key + k, fmt::format("the probe would leave {}'s window: {:.1f} mm from its centre "
                                  "along {}, the window reaches {:.1f} mm",
                                  b.name, next[axis] * 1e3, axis == 0 ? "x" : "y",
                                  b.half_size_m[axis] * 1e3));
      }
    }
    ProgramPhase p;
    p.kind = ProgramPhase::Kind::offset;
    p.step = key;
    p.sensor = sensor_;
    p.p_window_offset_m = Eigen::Vector3d(o.dx_m, o.dy_m, 0.0);
    p.rotation_tool_rad = Eigen::Vector3d(o.rx_rad, o.ry_rad, o.rz_rad);
    const double length_m = std::hypot(o.dx_m, o.dy_m);
    const double angle_rad = p.rotation_tool_rad.norm();
    p.sliding = length_m > 0.0;
    p.rotating = angle_rad > 0.0;
    if (!p.sliding && !p.rotating) fail(key, "an offset of nothing");
    // Quintic moves whose mean speed is the step's speed: a square's side at 10 mm/s takes
    // side / 10 mm/s, peaking at 15/8 of that halfway.
    p.duration_s = std::max(length_m / o.speed_m_s, angle_rad / o.rotation_speed_rad_s);
    offset_window_m_ = next;
    rotation_tool_rad_ += p.rotation_tool_rad;
    // The tip on the window there, turned as the offsets have turned it.
    Eigen::Isometry3d X = pose_along(last_tip_, cfg_.approach_height_m);
    X.translation() += b.X_base_window.linear() * Eigen::Vector3d(next.x(), next.y(), 0.0);
    X.linear() = X.linear() * rot(Eigen::Vector3d::UnitX(), rotation_tool_rad_.x()) *
                 rot(Eigen::Vector3d::UnitY(), rotation_tool_rad_.y()) *
                 rot(Eigen::Vector3d::UnitZ(), rotation_tool_rad_.z());
    reach(X, key, fmt::format("the offset pose on {}", b.name));
    out_.phases.push_back(std::move(p));
  }

  void calibrate(const scenario::CalibrateWristStep& c, const std::string& key) {
    if (stage_ == Stage::in_contact || stage_ == Stage::pressing) {
      fail(key, "the probe is on a sensor: release first");
    }
    // Over the sensor we are at, or the bench's first, at the transit height.
    Eigen::Isometry3d over = last_tip_;
    if (stage_ == Stage::free) {
      over.linear() = out_.bench.front().X_base_window.linear() *
                      rot(Eigen::Vector3d::UnitX(), std::numbers::pi);
      over.translation() = out_.bench.front().X_base_window.translation();
    }
    over.translation().z() = std::max(over.translation().z(), transit_z_m_);
    const double t = c.tilt_rad;
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                          z = Eigen::Vector3d::UnitZ();
    const std::vector<Eigen::Matrix3d> turns = {Eigen::Matrix3d::Identity(),
                                                rot(x, t),
                                                rot(x, -t),
                                                rot(y, t),
                                                rot(y, -t),
                                                rot(z, 1.2) * rot(x, t),
                                                rot(z, -1.2) * rot(y, -t)};
    for (size_t i = 0; i < turns.size(); ++i) {
      Eigen::Isometry3d X = over;
      X.linear() = over.linear() * turns[i];
      joint_move(X, key, -1, fmt::format("calibration pose {}", i));
      ProgramPhase p;
      p.kind = ProgramPhase::Kind::calibrate;
      p.step = key;
      p.hold_s = c.hold_s;
      p.last_calibration_pose = i + 1 == turns.size();
      out_.phases.push_back(std::move(p));
    }
    out_.calibration_poses += static_cast<int>(turns.size());
    stage_ = Stage::free;
  }

  void release(const scenario::ReleaseStep& r, const std::string& key) {
    if (stage_ != Stage::in_contact && stage_ != Stage::pressing) {
      fail(key, "release needs the probe on a sensor");
    }
    ProgramPhase p;
    p.kind = ProgramPhase::Kind::release;
    p.step = key;
    p.sensor = sensor_;
    p.speed_m_s = r.speed_m_s > 0.0 ? r.speed_m_s : cfg_.release_speed_m_s;
    out_.phases.push_back(std::move(p));
    stage_ = Stage::above;
    offset_window_m_.setZero();
    rotation_tool_rad_.setZero();
  }

  // What expand() would produce, counted without expanding, in doubles (1e5 nested four deep is
  // 1e20: no integer overflow, and precision does not matter against the limit). Each
  // for_each_sensor step adds the move_to before its steps.
  struct ExpandedCount {
    double steps = 0.0, presses = 0.0;
  };
  ExpandedCount count_expanded(const std::vector<scenario::ProgramStep>& steps,
                               double times) const {
    ExpandedCount c;
    for (const scenario::ProgramStep& st : steps) {
      if (st.repeat) {
        const ExpandedCount inner = count_expanded(st.repeat->steps, st.repeat->times);
        c.steps += inner.steps;
        c.presses += inner.presses;
      } else if (st.for_each_sensor) {
        const size_t n = st.for_each_sensor->sensors.empty() ? out_.bench.size()
                                                             : st.for_each_sensor->sensors.size();
        const ExpandedCount inner =
            count_expanded(st.for_each_sensor->steps, static_cast<double>(n));
        c.steps += inner.steps + static_cast<double>(n);
        c.presses += inner.presses;
      } else {
        c.steps += 1.0;
        if (st.press) c.presses += 1.0;
      }
    }
    c.steps *= times;
    c.presses *= times;
    return c;
  }

  // for_each_sensor's current sensor (-1: none); a move_to inside it is an error.
  void expand(const std::vector<scenario::ProgramStep>& steps, const std::string& path,
              int each_sensor) {
    for (size_t i = 0; i < steps.size(); ++i) {
      const scenario::ProgramStep& st = steps[i];
      const std::string at = fmt::format("{}[{}]", path, i);
      const int given = (st.move_to ? 1 : 0) + (st.approach ? 1 : 0) + (st.press ? 1 : 0) +
                        (st.offset ? 1 : 0) + (st.release ? 1 : 0) + (st.repeat ? 1 : 0) +
                        (st.for_each_sensor ? 1 : 0) + (st.calibrate_wrist ? 1 : 0);
      if (given != 1) {
        fail(at, fmt::format("a step is one of move_to, approach, press, offset, release, "
                             "repeat, for_each_sensor, calibrate_wrist; this one has {}",
                             given));
      }
      if (st.move_to) {
        if (each_sensor >= 0) {
          fail(at + ".move_to", "for_each_sensor moves to each sensor itself: no move_to inside");
        }
        move_to(*st.move_to, at + ".move_to");
      } else if (st.approach) {
        approach(*st.approach, at + ".approach");
      } else if (st.press) {
        press(*st.press, at + ".press");
      } else if (st.offset) {
        offset(*st.offset, at + ".offset");
      } else if (st.release) {
        release(*st.release, at + ".release");
      } else if (st.calibrate_wrist) {
        calibrate(*st.calibrate_wrist, at + ".calibrate_wrist");
      } else if (st.repeat) {
        if (st.repeat->steps.empty()) fail(at + ".repeat.steps", "nothing to repeat");
        for (int n = 0; n < st.repeat->times; ++n) {
          expand(st.repeat->steps, at + ".repeat.steps", each_sensor);
        }
      } else {
        const scenario::ForEachSensorStep& fe = *st.for_each_sensor;
        if (each_sensor >= 0) fail(at, "for_each_sensor inside for_each_sensor");
        if (fe.steps.empty()) fail(at + ".for_each_sensor.steps", "no steps");
        std::vector<int> sensors;
        for (size_t k = 0; k < fe.sensors.size(); ++k) {
          sensors.push_back(
              find_sensor(fe.sensors[k], fmt::format("{}.for_each_sensor.sensors[{}]", at, k)));
        }
        if (sensors.empty()) {
          for (size_t k = 0; k < out_.bench.size(); ++k) sensors.push_back(static_cast<int>(k));
        }
        for (int k : sensors) {
          scenario::MoveToStep m;
          m.sensor = out_.bench[static_cast<size_t>(k)].name;
          move_to(m, at + ".for_each_sensor");
          expand(fe.steps, at + ".for_each_sensor.steps", k);
        }
      }
    }
  }

  const scenario::LoadedScenario& loaded_;
  const scenario::Scenario& s_;
  const scenario::FingerprintTaskConfig& cfg_;
  const kinematics::RobotSpec& robot_;
  const tool::ToolModel& tool_;
  kinematics::Irb120Ik ik_;
  Eigen::VectorXd q_last_;
  CompiledProgram out_;
  Stage stage_ = Stage::free;
  int sensor_ = -1;
  Eigen::Isometry3d last_tip_ = Eigen::Isometry3d::Identity();
  Eigen::Vector2d offset_window_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d rotation_tool_rad_ = Eigen::Vector3d::Zero();
  double transit_z_m_ = 0.0;
};

}  // namespace

const char* to_string(ProgramPhase::Kind kind) {
  switch (kind) {
    case ProgramPhase::Kind::joint_move:
      return "move_to";
    case ProgramPhase::Kind::approach:
      return "approach";
    case ProgramPhase::Kind::press:
      return "press";
    case ProgramPhase::Kind::offset:
      return "offset";
    case ProgramPhase::Kind::release:
      return "release";
    case ProgramPhase::Kind::calibrate:
      return "calibrate_wrist";
  }
  return "?";
}

std::vector<BenchSensor> bench_sensors(const scenario::FingerprintTaskConfig& config) {
  std::vector<BenchSensor> out;
  for (const scenario::BenchSensorConfig& c : config.bench) {
    BenchSensor b;
    b.name = c.name;
    b.X_base_window.translation() =
        Eigen::Vector3d(c.window_center_m[0], c.window_center_m[1], c.window_center_m[2]);
    b.half_size_m = Eigen::Vector2d(c.window_size_m[0], c.window_size_m[1]) / 2.0;
    out.push_back(std::move(b));
  }
  return out;
}

CompiledProgram compile_program(const scenario::LoadedScenario& loaded,
                                const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                                const Eigen::VectorXd& home_q_rad) {
  return Compiler(loaded, robot, tool, home_q_rad).run();
}

}  // namespace testbed::tasks
