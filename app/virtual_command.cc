#include "app/virtual_command.h"

#include <fmt/format.h>

#include <optional>

#include "app/run_command.h"
#include "app/virtual_server_wiring.h"
#include "runner/cell.h"
#include "runner/render_observer.h"
#include "tool/ink_recorder.h"
#include "tool/tool_model.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::app {

namespace {

constexpr ServedCell kUrCell{"virtual ur", "ur5_draw", "name: virtual_ur\ncell: ur5_draw\n",
                             "the virtual UR controller serves the UR5 cell (ur5_draw)"};

}  // namespace

int virtual_ur_command(const VirtualUrRequest& request) {
  namespace vur = virtual_peer::ur;
  vur::VirtualUrOptions options;
  const std::optional<scenario::LoadedScenario> loaded = load_served_cell(
      kUrCell, request.scenario_file, request.overrides, request.faults,
      [&](const std::string& f) { options.faults.push_back(vur::parse_fault(f, true)); });
  if (!loaded) return kExitBadInput;
  if (request.version != "e-series" && request.version != "cb3") {
    fmt::print(stderr, "error: --version {}: e-series or cb3\n", request.version);
    return kExitBadInput;
  }
  warn_unless_loopback(request.host);
  const scenario::Scenario& s = loaded->scenario;
  const runner::Cell cell = runner::make_cell(*loaded);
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
  std::unique_ptr<runner::RenderObserver> renderer;
  const bool started = start_served(kUrCell, [&] {
    controller = std::make_unique<vur::VirtualUrController>(
        options, vur::VirtualUrCell{cell.sim_spec, tool::ToolModel::from(s.tool), s.paper, true});
    if (request.render) {
      renderer = std::make_unique<runner::RenderObserver>(controller->world(), s.outputs.render,
                                                          request.out_dir, controller->ink(),
                                                          tool::kPenWidth_m);
      controller->add_observer(renderer->as_tick_observer());
    }
    controller->start();
  });
  if (!started) return kExitHardwareFault;
  const vur::VirtualUrPorts p = controller->ports();
  serve_until_stopped(
      fmt::format("virtual ur: {} {:.0f} Hz on {}: rtde {} dashboard {} primary {} secondary {}",
                  options.e_series ? "e-Series URControl 5.11" : "CB3 URControl 3.15",
                  1.0 / controller->cycle_s(), request.host, p.rtde, p.dashboard, p.primary,
                  p.secondary),
      request.duration_s);
  controller->stop();
  if (renderer) renderer->close();
  fmt::print("virtual ur: stopped; {}; scripts run {} ignored {}; ink strokes {}; outputs in {}/\n",
             controller->status_line(), controller->scripts_run(), controller->scripts_ignored(),
             controller->ink_strokes(), request.out_dir);
  return kExitOk;
}

}  // namespace testbed::app
