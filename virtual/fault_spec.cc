#include "virtual/fault_spec.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace testbed::virtual_peer {

namespace {

// A time or an argument: the whole text a finite number >= 0 (from_chars alone takes "inf").
double number(std::string_view text, std::string_view whole) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v) || !(v >= 0.0)) {
    throw std::invalid_argument(fmt::format("fault '{}': '{}' is not a number >= 0", whole, text));
  }
  return v;
}

std::string kind_list(const FaultGrammar& grammar) {
  std::string list;
  for (const FaultKindName& k : grammar.kinds) {
    if (!list.empty()) list += ", ";
    list += k.name;
  }
  return list;
}

}  // namespace

FaultSpec parse_fault_spec(std::string_view text, const FaultGrammar& grammar, FaultTime time) {
  FaultSpec spec;
  std::string_view rest = text;
  std::string_view argument;
  if (const auto colon = rest.find(':'); colon != std::string_view::npos) {
    argument = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
  }
  std::string_view kind = rest;
  if (const auto at = rest.find('@'); at != std::string_view::npos) {
    if (time == FaultTime::forbidden) {
      throw std::invalid_argument(fmt::format("fault '{}': no @time in a control file", text));
    }
    kind = rest.substr(0, at);
    spec.at_s = number(rest.substr(at + 1), text);
  } else if (time == FaultTime::required) {
    throw std::invalid_argument(fmt::format("fault '{}': give the time, {}", text, grammar.usage));
  }
  bool found = false;
  for (std::size_t i = 0; i < grammar.kinds.size() && !found; ++i) {
    if (kind == grammar.kinds[i].name) {
      spec.kind = i;
      found = true;
    }
  }
  if (!found) {
    throw std::invalid_argument(
        fmt::format("fault '{}': no fault '{}' ({})", text, kind, kind_list(grammar)));
  }
  if (grammar.kinds[spec.kind].needs_argument && argument.empty()) {
    throw std::invalid_argument(fmt::format("fault '{}': {} needs :N ({})", text,
                                            grammar.kinds[spec.kind].name,
                                            grammar.argument_meaning));
  }
  if (!argument.empty()) spec.argument = number(argument, text);
  return spec;
}

}  // namespace testbed::virtual_peer
