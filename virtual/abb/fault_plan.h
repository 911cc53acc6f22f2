#pragma once
// Faults the virtual IRC5 injects on purpose, from its command line (`--fault
// KIND@SECONDS[:ARG]`, seconds after RAPID started):
//   drop:N       the next N EgmRobot messages are not sent
//   delay:S      the next EgmRobot message leaves S seconds late
//   silence      the controller stops sending EgmRobot (RAPID keeps running)
//   motors_off   the motors go off (an emergency stop released at once): RAPID stops, the arm
//                holds on its brakes, EgmRobot reports MOTORS_OFF and RAPID_STOPPED
//   rapid_stop   the RAPID program stops (the stop button): EgmRobot reports RAPID_STOPPED
//   garbage      every datagram to the PC is garbage instead of an EgmRobot from then on
#include <string>
#include <string_view>

namespace testbed::virtual_peer::abb {

enum class FaultKind { drop, delay, silence, motors_off, rapid_stop, garbage };
const char* to_string(FaultKind k);

struct FaultEvent {
  FaultKind kind = FaultKind::drop;
  double at_s = 0.0;      // after RAPID started
  double argument = 0.0;  // packets (drop) or seconds (delay)
};

// "drop@2:50", "motors_off@1.5"; throws std::invalid_argument naming the text at fault.
FaultEvent parse_fault(std::string_view text);

}  // namespace testbed::virtual_peer::abb
