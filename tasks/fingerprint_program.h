#pragma once
// Compiles a fingerprint test program (scenario/fingerprint_program.h) into the flat list of
// phases the fingerprint task runs on the one control loop, checking every step before anything
// moves: an unknown sensor, a pose the arm cannot reach (closed-form IK of every goal and of the
// pressed and offset poses), an offset that leaves the sensor's window, a force at or above the
// force limit, a step out of order (a press before an approach) are ScenarioErrors naming the
// step's key path (task.fingerprint.program[2].press.force_N) and its file:line.
//
// move_to compiles to joint moves through a transit height above the bench (leave the current
// sensor straight up, cross, come down above the next), so the probe never sweeps low over the
// plate or a phone between two sensors.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "kinematics/robots.h"
#include "scenario/loader.h"
#include "tool/tool_model.h"

namespace testbed::tasks {

// A sensor of the bench: its window's frame (origin at the centre on the surface, z the outward
// normal) in the base frame, and the window's half size.
struct BenchSensor {
  std::string name;
  Eigen::Isometry3d X_base_window = Eigen::Isometry3d::Identity();
  Eigen::Vector2d half_size_m = Eigen::Vector2d::Zero();
};

struct ProgramPhase {
  enum class Kind { joint_move, approach, press, offset, release, calibrate };
  Kind kind = Kind::joint_move;
  std::string step;  // the step's key path, for messages
  int sensor = -1;   // index into the bench
  // joint_move: the goal, and the tip pose there (the tool axis of the approach that follows).
  Eigen::VectorXd q_goal_rad;
  Eigen::Isometry3d X_base_tip_goal = Eigen::Isometry3d::Identity();
  double speed_m_s = 0.0;  // approach, release
  // press
  double force_N = 0.0;
  double hold_s = 0.0;
  bool until_capture = false;
  // offset: translation in the window's frame, rotation about the tool's axes at its tip.
  Eigen::Vector3d p_window_offset_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_tool_rad = Eigen::Vector3d::Zero();
  double duration_s = 0.0;
  bool sliding = false;                // the offset translates
  bool rotating = false;               // the offset turns the probe
  bool last_calibration_pose = false;  // calibrate: estimate after this hold (hold_s)
};

struct CompiledProgram {
  std::vector<BenchSensor> bench;
  std::vector<ProgramPhase> phases;
  int presses = 0;
  int captures_expected = 0;
  int calibration_poses = 0;
};

const char* to_string(ProgramPhase::Kind kind);

std::vector<BenchSensor> bench_sensors(const scenario::FingerprintTaskConfig& config);

// Throws ScenarioError (step path, file:line) for a program the robot cannot run.
CompiledProgram compile_program(const scenario::LoadedScenario& loaded,
                                const kinematics::RobotSpec& robot, const tool::ToolModel& tool,
                                const Eigen::VectorXd& home_q_rad);

}  // namespace testbed::tasks
