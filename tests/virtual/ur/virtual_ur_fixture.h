#pragma once
// The virtual UR controller's tests share these: the UR5 drawing cell, ports picked free at run
// time, and a bounded connect on loopback.
#include <chrono>

#include "net/tcp.h"
#include "runner/cell.h"
#include "scenario/scenario.h"
#include "virtual/ur/virtual_ur_controller.h"

namespace testbed::virtual_peer::ur::test {

inline VirtualUrCell ur5_cell() {
  const scenario::LoadedScenario loaded =
      scenario::parse_scenario("name: t\ncell: ur5_draw\n", "(test)");
  const runner::Cell cell = runner::make_cell(loaded);
  return {cell.sim_spec, tool::ToolModel::from(loaded.scenario.tool), loaded.scenario.paper, true};
}

inline VirtualUrOptions free_ports(bool e_series = true) {
  VirtualUrOptions o;
  o.rtde_port = o.dashboard_port = o.primary_port = o.secondary_port = 0;
  o.e_series = e_series;
  return o;
}

inline net::TcpStream connect(std::uint16_t port) {
  return net::TcpStream::connect("127.0.0.1", port, std::chrono::milliseconds(2000));
}

}  // namespace testbed::virtual_peer::ur::test
