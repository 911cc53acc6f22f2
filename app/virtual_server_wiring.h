#pragma once
// What `testbed virtual ur` and `testbed virtual abb` share around their controller: the cell
// they serve (a scenario, or the controller's default cell), the --fault texts, the warning for
// an address others can reach, and serving until Ctrl-C (SIGINT), SIGTERM or --duration.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenario/loader.h"

namespace testbed::app {

// The cell a virtual controller serves, and how its command names it in messages.
struct ServedCell {
  const char* peer = "";              // "virtual ur": the error prefix
  const char* cell = "";              // the one cell it serves, e.g. "ur5_draw"
  const char* default_scenario = "";  // the YAML used when no scenario file is given
  const char* why = "";               // the error for another cell, e.g. "serves the UR5 cell"
};

// The scenario (`scenario_file`, or the default cell's when empty, with the overrides) and each
// fault text handed to `parse_fault` (which throws std::invalid_argument). A scenario error, a
// cell other than the served one or a bad fault is printed and gives nullopt: exit 2.
std::optional<scenario::LoadedScenario> load_served_cell(
    const ServedCell& served, const std::string& scenario_file,
    const std::vector<std::string>& overrides, const std::vector<std::string>& faults,
    const std::function<void(const std::string&)>& parse_fault);

// A warning on stderr when `host` is not loopback: anyone on that network can move the arm.
void warn_unless_loopback(const std::string& host);

// Runs `start` (building and starting the controller); an exception from it is printed as
// "error: PEER: what" and gives false: exit 4.
bool start_served(const ServedCell& served, const std::function<void()>& start);

// Prints `ports_line` (the one line a script reads the ports from; ports 0 pick free ones) and
// returns once SIGINT or SIGTERM came or `duration_s` passed (0: no limit), looking every 20 ms;
// the controller runs on its own threads meanwhile.
void serve_until_stopped(const std::string& ports_line, double duration_s);

}  // namespace testbed::app
