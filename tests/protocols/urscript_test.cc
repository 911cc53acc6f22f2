// The ur backend's URScript control program against the URScript manual (e-Series / CB3
// "The URScript Programming Language"), not against its own formatter: every block that opens
// (def, if, elif/else inside it, while) is closed by `end`, every function it calls is one the
// manual defines (or its own), each call has the manual's arguments in the manual's order, and
// every register it touches is one of 24-47, the half the manual leaves to RTDE clients.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "protocols/urscript/control_program.h"

namespace testbed::protocols::urscript {
namespace {

std::vector<std::string> lines_of(const std::string& script) {
  std::vector<std::string> out;
  std::istringstream in(script);
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(' ');
    out.push_back(first == std::string::npos ? "" : line.substr(first));
  }
  return out;
}

TEST(UrscriptControlProgram, EveryBlockIsClosedByEnd) {
  int depth = 0, deepest = 0;
  for (const std::string& l : lines_of(control_program({}))) {
    if (l.rfind("def ", 0) == 0 || l.rfind("if ", 0) == 0 || l.rfind("while ", 0) == 0) {
      ASSERT_EQ(l.back(), ':') << l;
      ++depth;
    } else if (l.rfind("elif ", 0) == 0 || l == "else:") {
      ASSERT_GT(depth, 0) << l;  // continues the open `if`
    } else if (l == "end") {
      --depth;
      ASSERT_GE(depth, 0) << "an `end` with no block open";
    }
    deepest = std::max(deepest, depth);
  }
  EXPECT_EQ(depth, 0);
  EXPECT_GE(deepest, 4);  // def > while > if > if
}

TEST(UrscriptControlProgram, CallsOnlyTheManualsFunctionsWithTheirArguments) {
  const std::string script = control_program({0.05, 2.5});
  // The manual's functions (module and page: motion, interfaces, internals) and the program's.
  const std::set<std::string> known = {"textmsg",
                                       "write_output_integer_register",
                                       "read_input_integer_register",
                                       "read_input_float_register",
                                       "get_steptime",
                                       "servoj",
                                       "speedj",
                                       "stopj",
                                       "teach_mode",
                                       "end_teach_mode",
                                       "sync",
                                       "testbed_control"};
  const std::regex call(R"(([A-Za-z_][A-Za-z0-9_]*)\()");
  for (std::sregex_iterator it(script.begin(), script.end(), call), e; it != e; ++it) {
    const std::string name = (*it)[1];
    if (name == "def") continue;
    EXPECT_TRUE(known.count(name)) << "not a URScript function: " << name;
  }
  // servoj(q, a, v, t, lookahead_time, gain): a and v are unused by servoj (0), then the three
  // the PC sets (input doubles 30, 31, 32).
  EXPECT_NE(script.find("servoj(q, 0, 0, read_input_float_register(30), "
                        "read_input_float_register(31), read_input_float_register(32))"),
            std::string::npos);
  // speedj(qd, a, t): the acceleration from double 30, for one controller step.
  EXPECT_NE(script.find("speedj(q, read_input_float_register(30), get_steptime())"),
            std::string::npos);
  // stopj(a) when the PC goes quiet, with the header's deceleration; halt ends the program.
  EXPECT_NE(script.find("stopj(2.500000)"), std::string::npos);
  EXPECT_NE(script.find("halt"), std::string::npos);
  // q: six joints from input doubles 24..29, in order.
  EXPECT_NE(script.find("q = [read_input_float_register(24), read_input_float_register(25), "
                        "read_input_float_register(26), read_input_float_register(27), "
                        "read_input_float_register(28), read_input_float_register(29)]"),
            std::string::npos);
  // The watchdog compares controller time against 0.05 s.
  EXPECT_NE(script.find("if quiet_s > 0.050000:"), std::string::npos);
}

TEST(UrscriptControlProgram, TouchesOnlyRegisters24To47) {
  const std::string script = control_program({});
  const std::regex reg(
      R"((read_input_integer_register|read_input_float_register|write_output_integer_register)\((\d+))");
  int uses = 0;
  std::set<int> outputs;
  for (std::sregex_iterator it(script.begin(), script.end(), reg), e; it != e; ++it) {
    const int n = std::stoi((*it)[2]);
    EXPECT_GE(n, 24) << (*it)[0];
    EXPECT_LE(n, 47) << (*it)[0];
    if ((*it)[1] == "write_output_integer_register") outputs.insert(n);
    ++uses;
  }
  EXPECT_GE(uses, 14);                          // 2 integer inputs, 9 doubles, 2 outputs at least
  EXPECT_EQ(outputs, (std::set<int>{24, 25}));  // status and the watchdog echo
}

TEST(UrscriptControlProgram, RecognisesAHandWrittenHeaderAndRefusesOthers) {
  const auto o = parse_control_program(
      "# testbed control program v1 watchdog_s=0.1 stop_acceleration=3\ndef p():\nend\n");
  ASSERT_TRUE(o.has_value());
  EXPECT_DOUBLE_EQ(o->watchdog_s, 0.1);
  EXPECT_DOUBLE_EQ(o->stop_acceleration_rad_s2, 3.0);
  // Without stop_acceleration: the default.
  const auto d = parse_control_program("# testbed control program v1 watchdog_s=0.5");
  ASSERT_TRUE(d.has_value());
  EXPECT_DOUBLE_EQ(d->stop_acceleration_rad_s2, ControlProgramOptions{}.stop_acceleration_rad_s2);
  for (const char* other : {"def p():\nend\n", "# testbed control program v1\n",
                            "# testbed control program v1 watchdog_s=0\n",
                            "# testbed control program v1 watchdog_s=-1\n",
                            "# testbed control program v1 watchdog_s=600\n",
                            "# testbed control program v1 watchdog_s=x\n",
                            "\n# testbed control program v1 watchdog_s=0.1\n", ""}) {
    EXPECT_FALSE(parse_control_program(other).has_value()) << other;
  }
}

}  // namespace
}  // namespace testbed::protocols::urscript
