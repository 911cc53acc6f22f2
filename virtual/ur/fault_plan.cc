#include "virtual/ur/fault_plan.h"

#include <iterator>

#include "virtual/fault_spec.h"

namespace testbed::virtual_peer::ur {

namespace {

// In FaultKind's order: parse_fault_spec's kind index is the enum's value.
constexpr FaultKindName kKinds[] = {{"drop", true},        {"delay", true},
                                    {"disconnect", false}, {"protective_stop", false},
                                    {"estop", false},      {"power_off", false}};
static_assert(std::size(kKinds) == static_cast<std::size_t>(FaultKind::power_off) + 1);

constexpr FaultGrammar kGrammar{kKinds, kRobotFaultUsage, kRobotFaultArgument};

}  // namespace

const char* to_string(FaultKind k) { return kKinds[static_cast<std::size_t>(k)].name; }

FaultEvent parse_fault(std::string_view text, bool with_time) {
  const FaultSpec spec =
      parse_fault_spec(text, kGrammar, with_time ? FaultTime::required : FaultTime::forbidden);
  return FaultEvent{static_cast<FaultKind>(spec.kind), spec.at_s, spec.argument};
}

}  // namespace testbed::virtual_peer::ur
