#include "protocols/urscript/control_program.h"

#include <fmt/format.h>

#include <charconv>

namespace testbed::protocols::urscript {

namespace {

std::optional<double> option_value(std::string_view line, std::string_view key) {
  const std::string needle = std::string(key) + "=";
  const auto at = line.find(needle);
  if (at == std::string_view::npos) return std::nullopt;
  const char* begin = line.data() + at + needle.size();
  const char* end = line.data() + line.size();
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin) return std::nullopt;
  return value;
}

}  // namespace

std::string control_program(const ControlProgramOptions& o) {
  // servoj blocks for its time argument and the loop reads fresh registers every cycle, so the
  // robot follows the PC's stream with the lookahead and gain the PC chose; the watchdog
  // counts controller time since the counter last changed.
  return fmt::format(
      R"({header} watchdog_s={watchdog:.6f} stop_acceleration={stop:.6f}
def testbed_control():
  textmsg("testbed control program: started")
  write_output_integer_register({status}, {ready})
  last_counter = read_input_integer_register({wd})
  quiet_s = 0.0
  teaching = False
  while True:
    counter = read_input_integer_register({wd})
    if counter == last_counter:
      quiet_s = quiet_s + get_steptime()
    else:
      quiet_s = 0.0
      last_counter = counter
    end
    write_output_integer_register({echo}, counter)
    if quiet_s > {watchdog:.6f}:
      if teaching:
        end_teach_mode()
      end
      stopj({stop:.6f})
      write_output_integer_register({status}, {watchdog_status})
      textmsg("testbed control program: watchdog, the PC went quiet")
      halt
    end
    cmd = read_input_integer_register({cmd})
    q = [read_input_float_register({a0}), read_input_float_register({a1}), read_input_float_register({a2}), read_input_float_register({a3}), read_input_float_register({a4}), read_input_float_register({a5})]
    if cmd == {servoj}:
      servoj(q, 0, 0, read_input_float_register({a6}), read_input_float_register({a7}), read_input_float_register({a8}))
    elif cmd == {speedj}:
      speedj(q, read_input_float_register({a6}), get_steptime())
    elif cmd == {stopj}:
      stopj(read_input_float_register({a6}))
    elif cmd == {teach_on}:
      if not teaching:
        teach_mode()
        teaching = True
        write_output_integer_register({status}, {teaching_status})
      end
      sync()
    elif cmd == {teach_off}:
      if teaching:
        end_teach_mode()
        teaching = False
        write_output_integer_register({status}, {ready})
      end
      sync()
    else:
      sync()
    end
  end
end
testbed_control()
)",
      fmt::arg("header", kHeader), fmt::arg("watchdog", o.watchdog_s),
      fmt::arg("stop", o.stop_acceleration_rad_s2), fmt::arg("status", kStatusRegister),
      fmt::arg("echo", kWatchdogEchoRegister), fmt::arg("wd", kWatchdogRegister),
      fmt::arg("cmd", kCommandRegister), fmt::arg("ready", static_cast<int>(Status::ready)),
      fmt::arg("watchdog_status", static_cast<int>(Status::watchdog)),
      fmt::arg("teaching_status", static_cast<int>(Status::teaching)),
      fmt::arg("a0", kFirstArgumentRegister), fmt::arg("a1", kFirstArgumentRegister + 1),
      fmt::arg("a2", kFirstArgumentRegister + 2), fmt::arg("a3", kFirstArgumentRegister + 3),
      fmt::arg("a4", kFirstArgumentRegister + 4), fmt::arg("a5", kFirstArgumentRegister + 5),
      fmt::arg("a6", kFirstArgumentRegister + 6), fmt::arg("a7", kFirstArgumentRegister + 7),
      fmt::arg("a8", kFirstArgumentRegister + 8),
      fmt::arg("servoj", static_cast<int>(Command::servoj)),
      fmt::arg("speedj", static_cast<int>(Command::speedj)),
      fmt::arg("stopj", static_cast<int>(Command::stopj)),
      fmt::arg("teach_on", static_cast<int>(Command::teach_on)),
      fmt::arg("teach_off", static_cast<int>(Command::teach_off)));
}

std::optional<ControlProgramOptions> parse_control_program(std::string_view script) {
  const std::string_view first_line = script.substr(0, script.find('\n'));
  if (first_line.substr(0, kHeader.size()) != kHeader) return std::nullopt;
  ControlProgramOptions o;
  if (const auto v = option_value(first_line, "watchdog_s"); v && *v > 0.0 && *v < 60.0) {
    o.watchdog_s = *v;
  } else {
    return std::nullopt;
  }
  if (const auto v = option_value(first_line, "stop_acceleration"); v && *v > 0.0 && *v < 100.0) {
    o.stop_acceleration_rad_s2 = *v;
  }
  return o;
}

}  // namespace testbed::protocols::urscript
