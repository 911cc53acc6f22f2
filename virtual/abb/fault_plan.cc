#include "virtual/abb/fault_plan.h"

#include <fmt/format.h>

#include <charconv>
#include <stdexcept>

namespace testbed::virtual_peer::abb {

namespace {

constexpr FaultKind kKinds[] = {FaultKind::drop,       FaultKind::delay,      FaultKind::silence,
                                FaultKind::motors_off, FaultKind::rapid_stop, FaultKind::garbage};

double number(std::string_view text, std::string_view whole) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !(v >= 0.0)) {
    throw std::invalid_argument(fmt::format("fault '{}': '{}' is not a number >= 0", whole, text));
  }
  return v;
}

}  // namespace

const char* to_string(FaultKind k) {
  switch (k) {
    case FaultKind::drop:
      return "drop";
    case FaultKind::delay:
      return "delay";
    case FaultKind::silence:
      return "silence";
    case FaultKind::motors_off:
      return "motors_off";
    case FaultKind::rapid_stop:
      return "rapid_stop";
    case FaultKind::garbage:
      return "garbage";
  }
  return "?";
}

FaultEvent parse_fault(std::string_view text) {
  FaultEvent e;
  std::string_view rest = text;
  std::string_view argument;
  if (const auto colon = rest.find(':'); colon != std::string_view::npos) {
    argument = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
  }
  const auto at = rest.find('@');
  if (at == std::string_view::npos) {
    throw std::invalid_argument(
        fmt::format("fault '{}': give the time, KIND@SECONDS[:ARG] (e.g. drop@2:50)", text));
  }
  const std::string_view kind = rest.substr(0, at);
  e.at_s = number(rest.substr(at + 1), text);
  bool found = false;
  for (FaultKind k : kKinds) {
    if (kind == to_string(k)) {
      e.kind = k;
      found = true;
    }
  }
  if (!found) {
    throw std::invalid_argument(fmt::format(
        "fault '{}': unknown kind '{}' (drop, delay, silence, motors_off, rapid_stop, garbage)",
        text, kind));
  }
  const bool needs_argument = e.kind == FaultKind::drop || e.kind == FaultKind::delay;
  if (needs_argument && argument.empty()) {
    throw std::invalid_argument(
        fmt::format("fault '{}': {} needs :N (packets or seconds)", text, to_string(e.kind)));
  }
  if (!argument.empty()) e.argument = number(argument, text);
  return e;
}

}  // namespace testbed::virtual_peer::abb
