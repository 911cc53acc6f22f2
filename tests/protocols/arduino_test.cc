// Seed 2's Arduino force line: what Serial.println(force, 5) prints, parsed strictly; the
// splitter never holds more than a line's worth of a peer that sends no newline.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "protocols/arduino/force_line.h"

namespace testbed::protocols::arduino {
namespace {

std::vector<ParsedLine> feed(LineSplitter& s, const std::string& bytes) {
  std::vector<ParsedLine> out;
  for (char c : bytes) {
    if (auto p = s.push(static_cast<std::uint8_t>(c))) out.push_back(*p);
  }
  return out;
}

TEST(ArduinoLine, FormatsFiveDecimalsAndCrLf) {
  EXPECT_EQ(format_force_line(4.905), "4.90500\r\n");
  EXPECT_EQ(format_force_line(-0.123456), "-0.12346\r\n");
  EXPECT_EQ(format_force_line(0.0), "0.00000\r\n");
}

TEST(ArduinoLine, ParsesPlainDecimals) {
  EXPECT_DOUBLE_EQ(parse_force_line("4.90500").force_N, 4.905);
  EXPECT_DOUBLE_EQ(parse_force_line("-0.12346").force_N, -0.12346);
  EXPECT_DOUBLE_EQ(parse_force_line("12").force_N, 12.0);
  EXPECT_EQ(parse_force_line("12").error, LineError::none);
}

TEST(ArduinoLine, RejectsAnythingButANumber) {
  for (const char* bad : {"nan", "inf", "-inf", "ovf", "1e3", "+1.0", "1.", ".5", "1.0 N", " 1.0",
                          "1.0.0", "--1", "-", "0x10", "1,5"}) {
    EXPECT_EQ(parse_force_line(bad).error, LineError::not_a_number) << bad;
  }
  EXPECT_EQ(parse_force_line("").error, LineError::empty);
  EXPECT_EQ(parse_force_line(std::string(40, '1')).error, LineError::too_long);
}

TEST(ArduinoSplitter, SplitsRepliesAndCountsBadOnes) {
  LineSplitter s;
  const auto lines = feed(s, "1.50000\r\n\r\nabc\r\n-2.25000\r\n");
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_DOUBLE_EQ(lines[0].force_N, 1.5);
  EXPECT_EQ(lines[1].error, LineError::empty);
  EXPECT_EQ(lines[2].error, LineError::not_a_number);
  EXPECT_DOUBLE_EQ(lines[3].force_N, -2.25);
  EXPECT_EQ(s.stats().good, 2);
  EXPECT_EQ(s.stats().bad, 2);
  EXPECT_EQ(s.stats().bad_in_row, 0);  // the good line after them reset the run
}

TEST(ArduinoSplitter, AnOverlongLineIsOneBadFrameAndTheNextLineIsRead) {
  LineSplitter s;
  // 10 kB without a newline: held in at most kMaxLineBytes, then one bad frame.
  const auto lines = feed(s, std::string(10000, '7') + "\n3.00000\r\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].error, LineError::too_long);
  EXPECT_DOUBLE_EQ(lines[1].force_N, 3.0);
}

TEST(ArduinoSplitter, ConsecutiveBadLinesCountInARow) {
  LineSplitter s;
  feed(s, "x\r\ny\r\nnan\r\n");
  EXPECT_EQ(s.stats().bad_in_row, 3);
  EXPECT_STREQ(s.stats().last_error, "not a number");
}

}  // namespace
}  // namespace testbed::protocols::arduino
