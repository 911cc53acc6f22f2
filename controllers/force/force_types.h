#pragma once
// Types shared by the force controllers (testbed::controllers::force).
//
// The loop (one tool axis):
//   measurement F (N)  ->  controller  ->  velocity reference u (m/s)  ->  arm (velocity servo)
//   the arm integrates u; the contact turns penetration into force.
// Sign convention (all controllers):
//   * force_N is the compressive contact force, >= 0 when pressing (the thesis's sensor reads the
//     opposite sign along its z axis; see impedance_rls.h for how eq. 3.2 maps to this).
//   * velocity_m_s / position_m are along the tool axis, positive = pressing further into the
//     surface (so a positive u raises F).
//   * the force error is e = F_r - F: e > 0 (too little force) gives u > 0 (press further).
// Pure computation: no clock, no I/O. dt_s is the caller's sample period.
#include <cstdint>

namespace testbed::controllers::force {

struct ForceMeasurement {
  double force_N = 0.0;  // measured contact force (compressive > 0)
  // Optional measured tool motion along the axis (from the arm's encoders). Used by the RLS
  // regressor of ImpedanceRls; when has_motion is false it uses its own integrated references.
  bool has_motion = false;
  double position_m = 0.0;    // positive = into the surface
  double velocity_m_s = 0.0;  // positive = into the surface
};

struct ForceReference {
  double force_N = 0.0;  // desired contact force F_r
};

enum class ControlStatus : std::uint8_t {
  kOk = 0,
  kSaturated,     // the command was clipped by an output (or rate) limit
  kInvalidInput,  // non-finite input or dt_s <= 0: the previous command is held, state untouched
  kNotConverged,  // (MPC) the QP solver hit its iteration cap; the command is still feasible
};

const char* to_string(ControlStatus status);

struct ForceCommand {
  double velocity_m_s = 0.0;  // velocity reference along the tool axis (positive = pressing)
  double position_m = 0.0;    // x_{k+1} = x_k + dt u_k since reset(): the position reference
  ControlStatus status = ControlStatus::kOk;
};

}  // namespace testbed::controllers::force
