#include "app/virtual_command.h"

#include <fmt/format.h>

#include <optional>

#include "app/cell.h"
#include "app/peer_run_loop.h"
#include "app/render_observer.h"
#include "app/run_command.h"
#include "net/tcp.h"
#include "scenario/scenario_error.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::app {

namespace {

constexpr char kDefaultUrCell[] = "name: virtual_ur\ncell: ur5_draw\n";

}  // namespace

int virtual_ur_command(const VirtualUrRequest& request) {
  namespace vur = virtual_peer::ur;
  vur::VirtualUrOptions options;
  std::optional<scenario::LoadedScenario> loaded_holder;
  try {
    loaded_holder.emplace(request.scenario_file.empty()
                              ? scenario::parse_scenario(kDefaultUrCell,
                                                         "(virtual ur: cell ur5_draw)",
                                                         request.overrides)
                              : scenario::load_scenario(request.scenario_file, request.overrides));
    const scenario::LoadedScenario& loaded = *loaded_holder;
    if (loaded.scenario.cell != "ur5_draw") {
      throw scenario::ScenarioError(loaded.sources.where("cell"), "cell",
                                    "the virtual UR controller serves the UR5 cell (ur5_draw)");
    }
    for (const std::string& f : request.faults) options.faults.push_back(vur::parse_fault(f, true));
  } catch (const scenario::ScenarioError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "error: --fault {}\n", e.what());
    return kExitBadInput;
  }
  if (request.version != "e-series" && request.version != "cb3") {
    fmt::print(stderr, "error: --version {}: e-series or cb3\n", request.version);
    return kExitBadInput;
  }
  if (!net::is_loopback(request.host)) {
    fmt::print(stderr,
               "warning: serving on {} (not loopback): anyone on that network can move the "
               "simulated arm\n",
               request.host);
  }
  const scenario::LoadedScenario& loaded = *loaded_holder;
  const scenario::Scenario& s = loaded.scenario;
  const Cell cell = make_cell(loaded);
  options.host = request.host;
  options.rtde_port = static_cast<std::uint16_t>(request.rtde_port);
  options.dashboard_port = static_cast<std::uint16_t>(request.dashboard_port);
  options.primary_port = static_cast<std::uint16_t>(request.primary_port);
  options.secondary_port = static_cast<std::uint16_t>(request.secondary_port);
  options.e_series = request.version == "e-series";
  options.start_powered_off = request.powered_off;
  options.programs_dir = request.programs_dir;
  options.out_dir = request.out_dir;
  options.control_file = request.control_file;

  std::unique_ptr<vur::VirtualUrController> controller;
  std::unique_ptr<RenderObserver> renderer;
  try {
    controller = std::make_unique<vur::VirtualUrController>(
        options, vur::VirtualUrCell{cell.sim_spec, tool::ToolModel::from(s.tool), s.paper, true});
    if (request.render) {
      renderer = std::make_unique<RenderObserver>(controller->world(), s.outputs.render,
                                                  request.out_dir, controller->ink(), 0.0008);
      RenderObserver* r = renderer.get();
      controller->add_observer([r](const sim::World& w) { r->on_tick(w); });
    }
    controller->start();
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: virtual ur: {}\n", e.what());
    return kExitHardwareFault;
  }
  const vur::VirtualUrPorts p = controller->ports();
  // One line a script can read the ports from (ports 0 pick free ones).
  fmt::print("virtual ur: {} {:.0f} Hz on {}: rtde {} dashboard {} primary {} secondary {}\n",
             options.e_series ? "e-Series URControl 5.11" : "CB3 URControl 3.15",
             1.0 / controller->cycle_s(), request.host, p.rtde, p.dashboard, p.primary,
             p.secondary);
  std::fflush(stdout);

  run_until_stopped(request.duration_s);
  controller->stop();
  if (renderer) renderer->close();
  fmt::print("virtual ur: stopped; {}; scripts run {} ignored {}; ink strokes {}; outputs in {}/\n",
             controller->status_line(), controller->scripts_run(), controller->scripts_ignored(),
             controller->ink_strokes(), request.out_dir);
  return kExitOk;
}

}  // namespace testbed::app
