#pragma once
// The text of one injected fault, `KIND@SECONDS[:ARG]` (or `KIND[:ARG]` where no time is taken),
// split and checked the same way for every virtual peer (UR, IRC5, serial sensor). Each peer
// passes its own kinds; the result names the kind by its index in that list, so a peer keeps
// its kind table in its enum's order and turns the index back into its enum.
#include <cstddef>
#include <span>
#include <string_view>

namespace testbed::virtual_peer {

// One kind as it is typed; a kind that needs its :ARG is refused without one.
struct FaultKindName {
  const char* name = "";
  bool needs_argument = false;
};

// What one peer accepts.
struct FaultGrammar {
  std::span<const FaultKindName> kinds;  // in the order the error lists them
  // The usage the "give the time" error shows, e.g. "KIND@SECONDS[:ARG] (e.g. drop@2:50)".
  std::string_view usage;
  // What :N is, in the "needs :N" error, e.g. "packets or seconds".
  std::string_view argument_meaning;
};

// The robot peers' (UR, IRC5) usage and argument: their drop:N counts packets, delay:S seconds.
inline constexpr std::string_view kRobotFaultUsage = "KIND@SECONDS[:ARG] (e.g. drop@2:50)";
inline constexpr std::string_view kRobotFaultArgument = "packets or seconds";

// Whether the text carries an @SECONDS (the command line) or must not (a UR control file).
enum class FaultTime { required, forbidden };

struct FaultSpec {
  std::size_t kind = 0;   // index into FaultGrammar::kinds
  double at_s = 0.0;      // 0 when the time is forbidden
  double argument = 0.0;  // 0 when there is no :ARG (or it is empty)
};

// Throws std::invalid_argument naming the text at fault: no (or an unwanted) @time, a kind not
// in the grammar (the accepted kinds listed), a time or argument that is not a finite number
// >= 0, or a missing argument the kind needs.
FaultSpec parse_fault_spec(std::string_view text, const FaultGrammar& grammar,
                           FaultTime time = FaultTime::required);

}  // namespace testbed::virtual_peer
