#include "virtual/abb/fault_plan.h"

#include <iterator>

#include "virtual/fault_spec.h"

namespace testbed::virtual_peer::abb {

namespace {

// In FaultKind's order: parse_fault_spec's kind index is the enum's value.
constexpr FaultKindName kKinds[] = {{"drop", true},        {"delay", true},
                                    {"silence", false},    {"motors_off", false},
                                    {"rapid_stop", false}, {"garbage", false}};
static_assert(std::size(kKinds) == static_cast<std::size_t>(FaultKind::garbage) + 1);

constexpr FaultGrammar kGrammar{kKinds, kRobotFaultUsage, kRobotFaultArgument};

}  // namespace

const char* to_string(FaultKind k) { return kKinds[static_cast<std::size_t>(k)].name; }

FaultEvent parse_fault(std::string_view text) {
  const FaultSpec spec = parse_fault_spec(text, kGrammar);
  return FaultEvent{static_cast<FaultKind>(spec.kind), spec.at_s, spec.argument};
}

}  // namespace testbed::virtual_peer::abb
