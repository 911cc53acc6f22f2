#include "protocols/arduino/force_line.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace testbed::protocols::arduino {

std::string format_force_line(double force_N) {
  char buf[64];
  const int n = std::snprintf(buf, sizeof buf, "%.*f\r\n", kDecimals, force_N);
  return std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0);
}

const char* to_string(LineError e) {
  switch (e) {
    case LineError::none:
      return "none";
    case LineError::empty:
      return "empty line";
    case LineError::too_long:
      return "line too long";
    case LineError::not_a_number:
      return "not a number";
  }
  return "?";
}

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// -?[0-9]+(\.[0-9]+)? : what println(float, 5) prints for a finite value.
bool is_plain_decimal(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  const std::size_t int_start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  if (i == int_start) return false;
  if (i == s.size()) return true;
  if (s[i] != '.') return false;
  ++i;
  const std::size_t frac_start = i;
  while (i < s.size() && is_digit(s[i])) ++i;
  return i > frac_start && i == s.size();
}

}  // namespace

ParsedLine parse_force_line(std::string_view line) {
  if (line.empty()) return {LineError::empty, 0.0};
  if (line.size() + 2 > kMaxLineBytes) return {LineError::too_long, 0.0};
  if (!is_plain_decimal(line)) return {LineError::not_a_number, 0.0};
  double value = 0.0;
  const auto [end, ec] = std::from_chars(line.data(), line.data() + line.size(), value);
  if (ec != std::errc() || end != line.data() + line.size() || !std::isfinite(value)) {
    return {LineError::not_a_number, 0.0};
  }
  return {LineError::none, value};
}

std::optional<ParsedLine> LineSplitter::push(std::uint8_t byte) {
  if (byte != '\n') {
    if (length_ < sizeof line_) {
      line_[length_++] = static_cast<char>(byte);
    } else {
      overflow_ = true;  // keep dropping until the newline
    }
    return std::nullopt;
  }
  std::string_view line(line_, length_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const ParsedLine parsed =
      overflow_ ? ParsedLine{LineError::too_long, 0.0} : parse_force_line(line);
  reset_line();
  if (parsed.error == LineError::none) {
    stats_.count_good();
  } else {
    stats_.count_bad(to_string(parsed.error));
  }
  return parsed;
}

}  // namespace testbed::protocols::arduino
