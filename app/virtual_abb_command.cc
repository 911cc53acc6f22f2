#include "app/virtual_abb_command.h"

#include <fmt/format.h>

#include <optional>

#include "app/run_command.h"
#include "app/virtual_server_wiring.h"
#include "runner/cell.h"
#include "virtual/abb/virtual_abb_controller.h"

namespace testbed::app {

namespace {

constexpr ServedCell kAbbCell{
    "virtual abb", "irb120_fingerprint", "name: virtual_abb\ncell: irb120_fingerprint\n",
    "the virtual ABB controller serves the IRB120 cell (irb120_fingerprint)"};

}  // namespace

int virtual_abb_command(const VirtualAbbRequest& request) {
  namespace vabb = virtual_peer::abb;
  vabb::VirtualAbbOptions options;
  const std::optional<scenario::LoadedScenario> loaded = load_served_cell(
      kAbbCell, request.scenario_file, request.overrides, request.faults,
      [&](const std::string& f) { options.faults.push_back(vabb::parse_fault(f)); });
  if (!loaded) return kExitBadInput;
  const auto port_ok = [](int p, bool zero_ok) {
    return (zero_ok && p == 0) || (p > 0 && p < 65536);
  };
  if (!port_ok(request.rws_port, true) || !port_ok(request.egm_port, true) ||
      !port_ok(request.pc_port, false)) {
    fmt::print(stderr,
               "error: ports are 1..65535 (--rws-port and the controller's UDP port may "
               "be 0: a free one)\n");
    return kExitBadInput;
  }
  if (request.sample_rate_ms < 4 || request.sample_rate_ms % 4 != 0 ||
      request.sample_rate_ms > 1000) {
    fmt::print(stderr, "error: --sample-rate-ms {}: EGM's sample rate is a multiple of 4 ms\n",
               request.sample_rate_ms);
    return kExitBadInput;
  }
  warn_unless_loopback(request.host);
  const runner::Cell cell = runner::make_cell(*loaded);
  options.host = request.host;
  options.rws_port = static_cast<std::uint16_t>(request.rws_port);
  options.egm_port = static_cast<std::uint16_t>(request.egm_port);
  options.pc_host = request.pc_host;
  options.pc_port = static_cast<std::uint16_t>(request.pc_port);
  options.sample_rate_ms = request.sample_rate_ms;
  options.user = request.user;
  options.password = request.password;
  options.out_dir = request.out_dir;

  std::unique_ptr<vabb::VirtualAbbController> controller;
  const bool started = start_served(kAbbCell, [&] {
    controller = std::make_unique<vabb::VirtualAbbController>(options, cell.sim_spec);
    controller->start();
  });
  if (!started) return kExitHardwareFault;
  const vabb::VirtualAbbPorts p = controller->ports();
  serve_until_stopped(
      fmt::format("virtual abb: IRC5 RobotWare 6, IRB120, EGM every {} ms, on {}: "
                  "rws {} egm-pc {} egm-robot {}",
                  request.sample_rate_ms, request.host, p.rws, request.pc_port, p.egm),
      request.duration_s);
  controller->stop();
  fmt::print("virtual abb: stopped; {}; outputs in {}/\n", controller->status_line(),
             request.out_dir);
  return kExitOk;
}

}  // namespace testbed::app
