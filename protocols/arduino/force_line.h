#pragma once
// Seed 2's Arduino strain-gauge sensor (firmware/arduino_force_sensor/): the host sends the
// request byte 't', the Arduino answers one line, the filtered force in newtons with 5 decimals
// as Serial.println(force, 5) prints it ("-0.12345\r\n"). Pure bytes <-> values: the backend
// (hal/serial) and the virtual sensor (virtual/sensor) share it.
//
// The parser is strict: an optional '-', digits, optionally '.' and digits, and nothing else.
// Arduino prints "nan", "inf" and "ovf" for values it cannot print: those, empty lines, other
// text and lines longer than kMaxLineBytes are bad frames.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "protocols/wire/frame_stats.h"

namespace testbed::protocols::arduino {

inline constexpr std::uint8_t kRequestByte = 't';
inline constexpr int kDecimals = 5;
inline constexpr double kResolution_N = 1e-5;  // 5 decimals
// The longest line the parser accepts, terminator included: "-1000000.00000\r\n" is 16 bytes;
// a load cell that reads more than that is broken.
inline constexpr std::size_t kMaxLineBytes = 32;
inline constexpr int kDefaultBaud = 115200;

// "12.34568\r\n"
std::string format_force_line(double force_N);

enum class LineError { none, empty, too_long, not_a_number };
const char* to_string(LineError e);

struct ParsedLine {
  LineError error = LineError::none;
  double force_N = 0.0;
};
// One line without its terminator ('\n' and an optional '\r' before it removed).
ParsedLine parse_force_line(std::string_view line);

// Splits a byte stream into lines and parses each. Holds at most kMaxLineBytes: a longer line is
// a bad frame, and its bytes up to the next '\n' are dropped.
class LineSplitter {
 public:
  // A byte in; a parsed line (good or bad) when the byte ended one.
  std::optional<ParsedLine> push(std::uint8_t byte);
  const wire::FrameStats& stats() const { return stats_; }
  void reset_line() {
    length_ = 0;
    overflow_ = false;
  }

 private:
  char line_[kMaxLineBytes] = {};
  std::size_t length_ = 0;
  bool overflow_ = false;
  wire::FrameStats stats_;
};

}  // namespace testbed::protocols::arduino
