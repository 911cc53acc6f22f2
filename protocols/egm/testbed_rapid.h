#pragma once
// The interface of the project's RAPID module (hal/abb/rapid/TestbedEGM.mod) as the PC and the
// virtual IRC5 see it: the variables the `abb` backend sets over RWS before it starts RAPID, and
// what the module does with them. The RAPID file and this header change together.
//
//   PERS num egm_sample_ms        EGMActJoint \SampleRate (ms, a multiple of 4; 4 = 250 Hz)
//   PERS num egm_comm_timeout_s   EGMSetupUC \CommTimeout (s without an EgmSensor before the
//                                 robot stops, error 41822)
//   PERS num egm_convergence_deg  EGMActJoint \J1..\J6 convergence band (degrees)
//
// The module's main: EGMGetId, EGMSetupUC ROB_1 ... "UCdevice" \Joint \CommTimeout,
// EGMActJoint (tool0, wobj0, \SampleRate, \MaxSpeedDeviation), EGMRunJoint EGM_STOP_HOLD with a
// condition time long enough to run until the PC's program ends it, then EGMStop.
namespace testbed::protocols::egm {

inline constexpr char kDefaultRapidTask[] = "T_ROB1";
inline constexpr char kDefaultRapidModule[] = "TestbedEGM";
inline constexpr char kSampleRateVariable[] = "egm_sample_ms";
inline constexpr char kCommTimeoutVariable[] = "egm_comm_timeout_s";
inline constexpr char kConvergenceVariable[] = "egm_convergence_deg";
// EGM's sample rates are multiples of the controller's 4 ms motion cycle.
inline constexpr int kMotionCycleMs = 4;
inline constexpr int kDefaultUdpPort = 6510;

}  // namespace testbed::protocols::egm
