#include "app/virtual_server_wiring.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "app/stop_on_signal.h"
#include "net/tcp.h"
#include "scenario/scenario_error.h"

namespace testbed::app {

std::optional<scenario::LoadedScenario> load_served_cell(
    const ServedCell& served, const std::string& scenario_file,
    const std::vector<std::string>& overrides, const std::vector<std::string>& faults,
    const std::function<void(const std::string&)>& parse_fault) {
  try {
    scenario::LoadedScenario loaded =
        scenario_file.empty()
            ? scenario::parse_scenario(served.default_scenario,
                                       fmt::format("({}: cell {})", served.peer, served.cell),
                                       overrides)
            : scenario::load_scenario(scenario_file, overrides);
    if (loaded.scenario.cell != served.cell) {
      throw scenario::ScenarioError(loaded.sources.where("cell"), "cell", served.why);
    }
    for (const std::string& f : faults) parse_fault(f);
    return loaded;
  } catch (const scenario::ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: --fault {}\n", e.what());
  }
  return std::nullopt;
}

void warn_unless_loopback(const std::string& host) {
  if (net::is_loopback(host)) return;
  fmt::print(stderr,
             "warning: serving on {} (not loopback): anyone on that network can move the "
             "simulated arm\n",
             host);
}

bool start_served(const ServedCell& served, const std::function<void()>& start) {
  try {
    start();
    return true;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}: {}\n", served.peer, e.what());
    return false;
  }
}

void serve_until_stopped(const std::string& ports_line, double duration_s) {
  fmt::print("{}\n", ports_line);
  std::fflush(stdout);
  const StopOnSignal signals;
  const auto start = std::chrono::steady_clock::now();
  while (!signals.stop().load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (duration_s > 0.0 && elapsed >= duration_s) break;
  }
}

}  // namespace testbed::app
