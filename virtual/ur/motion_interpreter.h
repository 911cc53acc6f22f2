#pragma once
// What the project's URScript control program does with the registers, executed natively by
// the virtual controller once per controller cycle (it has no URScript interpreter; it
// recognises the program by its header, protocols/urscript/control_program.h).
//
//   servoj(q, t, lookahead, gain): the controller moves its set point from where it is to q
//     over t seconds (linear interpolation at the controller rate, velocity feed-forward the
//     segment's slope). A new target restarts the segment from the current set point. Speed
//     scaling stretches the controller's time (the set point falls behind the stream, as on
//     the robot). Lookahead and gain are range-checked as the robot does (0.03-0.2 s,
//     100-2000); their filtering is not modelled.
//   speedj(qd, a): the set point's speed ramps to qd at acceleration a.
//   stopj(a): the speed ramps to zero at a.
//   teach mode: the set point follows the measured joints (nothing pushes the sim arm, so it
//     stands).
//   watchdog: the counter register unchanged for longer than the program's watchdog time
//     stops the arm (stopj) and ends the program.
#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "protocols/urscript/control_program.h"

namespace testbed::virtual_peer::ur {

struct ProgramRegisters {
  int command = 0;
  int watchdog_counter = 0;
  std::array<double, 9> args{};  // input_double_register_24..32
};

struct InterpreterOutput {
  Eigen::VectorXd q_set_rad;  // the joint set point at the end of this cycle
  Eigen::VectorXd qd_set_rad_s;
  protocols::urscript::Status status = protocols::urscript::Status::ready;
  bool teach_mode = false;
  std::optional<std::string> error;  // a fault the robot would raise (bad servoj arguments)
};

class MotionInterpreter {
 public:
  MotionInterpreter(protocols::urscript::ControlProgramOptions options, Eigen::VectorXd q_start_rad,
                    double cycle_s);
  // One controller cycle; `speed_scaling` in [0, 1]; `q_measured_rad` for teach mode.
  InterpreterOutput step(const ProgramRegisters& registers, double speed_scaling,
                         const Eigen::VectorXd& q_measured_rad);
  bool finished() const { return finished_; }  // the program ended (watchdog)

 private:
  protocols::urscript::ControlProgramOptions options_;
  double cycle_s_;
  Eigen::VectorXd q_set_, qd_set_;
  // servoj segment
  Eigen::VectorXd segment_start_, segment_end_;
  double segment_time_s_ = 0.0, segment_elapsed_s_ = 0.0;
  bool have_segment_ = false;
  int last_counter_ = 0;
  bool first_cycle_ = true;
  double quiet_s_ = 0.0;
  bool teaching_ = false;
  bool finished_ = false;
  std::array<double, 6> last_servo_target_{};
};

}  // namespace testbed::virtual_peer::ur
