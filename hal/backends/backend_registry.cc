#include "hal/backends/backend_registry.h"

#include <fmt/format.h>

#include "hal/abb/abb_devices.h"
#include "hal/backends/serial_section.h"
#include "hal/command/command_fingerprint_sensor.h"
#include "hal/mock/mock_backend.h"
#include "hal/mock/streaming_mock.h"
#include "hal/realtime_clock.h"
#include "hal/replay/replay_backend.h"
#include "hal/ur/ur_devices.h"
#include "scenario/yaml_writer.h"

namespace testbed::hal::backends {

namespace {

const scenario::DeviceConfig& device_config(const scenario::DevicesConfig& d,
                                            std::string_view name) {
  if (name == "tool_force") return d.tool_force;
  if (name == "plate") return d.plate;
  if (name == "wrist") return d.wrist;
  if (name == "fingerprint") return d.fingerprint;
  return d.arm;
}

Eigen::Vector3d vec3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

mock::StreamFaults faults(const scenario::MockRtBackendConfig& c) {
  return {c.drop_every_n, c.delay_every_n, c.delay_s, c.silent_after_s};
}

double stream_rate_hz(const scenario::MockRtBackendConfig& c, const CellContext& cell) {
  return c.rate_hz > 0.0 ? c.rate_hz : 1.0 / cell.control_period_s;
}

replay::ReplayContext replay_context(const CellContext& cell) {
  return {cell.arm_info, cell.flange_pose, cell.control_period_s, cell.scenario_dir};
}

void check_replay(const scenario::DevicesConfig& devices, const std::string& name,
                  const CellContext& cell) {
  const replay::ReplayBackendConfig* arm =
      devices.arm.backend == "replay" ? &devices.arm.replay : nullptr;
  if (auto problem = replay::check_replay_device(name, device_config(devices, name).replay, arm,
                                                 replay_context(cell))) {
    throw BackendConfigError(problem->key, problem->message);
  }
}

ForceSensorInfo mock_sensor_info(std::string_view device) {
  return {device == "plate" ? "plate" : "tool0", device == "wrist" ? 3 : 1, 0.0};
}

}  // namespace

const std::vector<Backend>& registry() {
  static const std::vector<Backend> backends = {
      {"sim",
       "MuJoCo: the cell's model stepped in lockstep with the loop (deterministic); arm, tool "
       "force and the cell's plate and wrist sensors, the bench's fingerprint sensors (a "
       "synthetic finger through the probe's contact). Configured by world: (sim only).",
       true,
       true,
       true,
       {},
       true},
      {"mock",
       "No physics, stepped with the loop: the arm is a perfect servo (its state is the last "
       "command one period later); a force sensor reads a constant.",
       true, true, false, [] { return scenario::to_yaml(scenario::MockBackendConfig{}); }},
      {"mock_rt",
       "No physics, streaming on its own thread at its own rate, as a networked controller or "
       "sensor does: the arm paces the loop in real time; packets can be dropped, delayed or "
       "stop (fault injection, for testing the real-time loop and its watchdog).",
       true, true, false, [] { return scenario::to_yaml(scenario::MockRtBackendConfig{}); }},
      {"ur",
       "A Universal Robots controller (CB3 or e-Series; or `testbed virtual ur`) over RTDE at "
       "the control rate, its dashboard and the script port: servoj streamed through the "
       "project's control program, the tool force from the controller's TCP force. UR5 cell.",
       true, true, false, [] { return scenario::to_yaml(scenario::UrBackendConfig{}); }, false},
      {"abb",
       "An ABB IRC5 with an IRB120 (RobotWare 6; or `testbed virtual abb`) over Robot Web "
       "Services 1.0 (digest auth: motors on, the project's RAPID module started) and EGM in "
       "joint mode (UDP, one EgmSensor per EgmRobot at the control rate); tool_force and wrist "
       "from EGM's measuredForce (needs the Force Control option). IRB120 cell.",
       true, true, false, [] { return scenario::to_yaml(scenario::AbbBackendConfig{}); }, false},
      {"command",
       "Fingerprint sensors only: a vendor's capture tool run as an external program, `program "
       "args... --sensor <id> --out <file.pgm>`, exit 0 once it wrote the image (8-bit binary "
       "PGM).",
       false, false, false, [] { return scenario::to_yaml(scenario::CommandBackendConfig{}); },
       true},
      {"serial",
       "Force sensors on a serial port (tool_force, plate, wrist; with any arm: a sim arm with a "
       "serial plate sensor is hardware in the loop): seed 2's Arduino strain gauge (protocol "
       "arduino, 't' polled, one axis) or an OptoForce/OnRobot OMD DAQ (optoforce, 3 axes); or "
       "`testbed virtual sensor`'s pty.",
       false, true, false, [] { return scenario::to_yaml(scenario::SerialBackendConfig{}); },
       false},
      {"replay",
       "A recorded run's log.csv played back (a run on hardware re-analysed, re-reported or "
       "watched without the robot): the arm's joints and flange pose, the sensors' forces; "
       "commands are ignored; the run ends with the recording. As fast as the loop runs, or in "
       "real time by the recording's timestamps.",
       true, true, false, [] { return scenario::to_yaml(replay::ReplayBackendConfig{}); }, false},
  };
  return backends;
}

const Backend* find_backend(std::string_view name) {
  for (const Backend& b : registry()) {
    if (b.name == name) return &b;
  }
  return nullptr;
}

void resolve_followers(scenario::DevicesConfig& devices) {
  // A UR controller measures the force on its own TCP: with the arm on `ur`, a tool force left
  // on the simulation (the default) is the controller's, so switching the arm is enough.
  if (devices.arm.backend == "ur" && devices.tool_force.backend == "sim") {
    devices.tool_force.backend = "ur";
  }
}

void check_devices(const scenario::DevicesConfig& devices, const CellContext& cell) {
  const std::string& arm_backend = devices.arm.backend;
  if (arm_backend == "ur") {
    if (cell.cell != "ur5_draw") {
      throw BackendConfigError("devices.arm.backend",
                               fmt::format("the ur backend drives a Universal Robots arm; the {} "
                                           "cell's arm is not one (use abb, sim or mock)",
                                           cell.cell));
    }
    if (devices.arm.ur.host.empty()) {
      throw BackendConfigError("devices.arm.ur.host",
                               "the ur backend needs the robot's address (devices.arm.ur.host: "
                               "192.168.1.10, or 127.0.0.1 for testbed virtual ur)");
    }
  }
  if (arm_backend == "abb") {
    if (cell.cell != "irb120_fingerprint") {
      throw BackendConfigError("devices.arm.backend",
                               fmt::format("the abb backend drives an ABB IRB120 over EGM; the {} "
                                           "cell's arm is not one (use ur, sim or mock)",
                                           cell.cell));
    }
    if (devices.arm.abb.host.empty()) {
      throw BackendConfigError("devices.arm.abb.host",
                               "the abb backend needs the controller's address "
                               "(devices.arm.abb.host: 192.168.125.1, or 127.0.0.1 for testbed "
                               "virtual abb)");
    }
    // EGM's sample rate is the loop's: a whole multiple of the controller's 4 ms motion cycle.
    const double sample_ms = cell.control_period_s * 1e3;
    const long whole_ms = std::lround(sample_ms);
    if (std::abs(sample_ms - static_cast<double>(whole_ms)) > 1e-6 || whole_ms % 4 != 0 ||
        whole_ms <= 0) {
      throw BackendConfigError(
          "control.rate_hz",
          fmt::format("{:.6g} Hz: with the arm on abb the loop runs at EGM's sample rate, whose "
                      "period is a multiple of 4 ms (250, 125, 83.33, 62.5, 50 Hz ...)",
                      1.0 / cell.control_period_s));
    }
  }
  std::vector<std::string> names{"arm"};
  names.insert(names.end(), cell.force_sensors.begin(), cell.force_sensors.end());
  for (const char* optional : {"plate", "wrist"}) {
    const bool in_cell = std::find(names.begin(), names.end(), optional) != names.end();
    if (!in_cell && device_config(devices, optional).backend != "sim") {
      throw BackendConfigError(fmt::format("devices.{}.backend", optional),
                               fmt::format("the {} cell has no {} sensor", cell.cell, optional));
    }
  }
  if (cell.fingerprint_sensor_ids.empty()) {
    if (devices.fingerprint.backend != "sim") {
      throw BackendConfigError("devices.fingerprint.backend",
                               fmt::format("the {} cell has no fingerprint sensors", cell.cell));
    }
  } else {
    names.emplace_back("fingerprint");
  }
  for (const std::string& name : names) {
    const scenario::DeviceConfig& c = device_config(devices, name);
    const std::string key = fmt::format("devices.{}.backend", name);
    const Backend* backend = find_backend(c.backend);
    if (!backend) throw BackendConfigError(key, fmt::format("no backend '{}'", c.backend));
    const bool serves = name == "arm"           ? backend->provides_arm
                        : name == "fingerprint" ? backend->provides_fingerprint
                                                : backend->provides_force_sensors;
    if (!serves) {
      throw BackendConfigError(key,
                               fmt::format("backend '{}' cannot serve the {}", c.backend, name));
    }
    // A simulated sensor measures the simulated arm's contact: without the sim arm it would
    // measure nothing real.
    if (name != "arm" && c.backend == "sim" && arm_backend != "sim") {
      // EGM's measuredForce exists only with the Force Control option: no silent follower, the
      // user chooses.
      const std::string choices =
          arm_backend == "abb"
              ? name == "plate" ? " (serial: a load cell on this PC's serial port; or mock)"
                                : " (abb: the robot's force sensor through EGM's measuredForce, "
                                  "which needs the Force Control option on the IRC5 and which "
                                  "testbed virtual abb reports; serial: a sensor on this PC's "
                                  "serial port; or mock)"
              : "";
      throw BackendConfigError(
          key, fmt::format("a simulated {} needs the simulated arm (devices.arm.backend is '{}'): "
                           "give this device a backend of its own{}",
                           name, arm_backend, choices));
    }
    if (name != "arm" && c.backend == "abb" && arm_backend != "abb") {
      throw BackendConfigError(key, fmt::format("an abb {} is the ABB robot's force sensor (EGM "
                                                "measuredForce): it needs devices.arm.backend: "
                                                "abb (it is '{}')",
                                                name, arm_backend));
    }
    if (name == "plate" && c.backend == "abb") {
      throw BackendConfigError(key,
                               "an ABB controller has no plate sensor: give the plate a "
                               "sensor of its own (serial, mock)");
    }
    if (name != "arm" && c.backend == "ur" && arm_backend != "ur") {
      throw BackendConfigError(key, fmt::format("a ur {} is the UR arm's TCP force: it needs "
                                                "devices.arm.backend: ur (it is '{}')",
                                                name, arm_backend));
    }
    if (name != "arm" && name != "tool_force" && c.backend == "ur") {
      throw BackendConfigError(key, fmt::format("a UR controller has no {} sensor", name));
    }
    if (c.backend == "serial") check_serial_config(c.serial, name);
    if (c.backend == "replay") check_replay(devices, name, cell);
    if (c.backend == "mock_rt") {
      const double rate_hz = stream_rate_hz(c.mock_rt, cell);
      if (name == "arm" && std::abs(rate_hz * cell.control_period_s - 1.0) > 1e-9) {
        throw BackendConfigError(
            fmt::format("devices.{}.mock_rt.rate_hz", name),
            fmt::format("{} Hz: the arm's stream paces the loop, so it must run at the control "
                        "rate {} Hz",
                        rate_hz, 1.0 / cell.control_period_s));
      }
    }
  }
}

AssembledRig assemble_rig(const scenario::DevicesConfig& devices, const CellContext& cell) {
  check_devices(devices, cell);
  AssembledRig out;
  const scenario::DeviceConfig& arm_config = devices.arm;
  std::shared_ptr<Clock> clock;
  std::shared_ptr<Arm> arm;
  std::shared_ptr<ur::UrConnection> ur_connection;
  std::shared_ptr<abb::AbbConnection> abb_connection;
  if (arm_config.backend == "sim") {
    out.sim = std::make_shared<sim::SimBackend>(cell.sim_spec);
    clock = out.sim->clock();
    arm = out.sim->arm();
  } else if (arm_config.backend == "mock") {
    auto mock_clock = std::make_shared<mock::MockClock>(cell.control_period_s);
    auto mock_arm =
        std::make_shared<mock::MockArm>("arm", cell.arm_info, cell.q_initial_rad, mock_clock);
    if (cell.flange_pose) mock_arm->set_tool_pose_source(cell.flange_pose);
    clock = mock_clock;
    arm = mock_arm;
  } else if (arm_config.backend == "ur") {
    const scenario::UrBackendConfig& c = arm_config.ur;
    auto signal = std::make_shared<PacketSignal>();
    ur::UrOptions options;
    options.host = c.host;
    options.rtde_port = static_cast<std::uint16_t>(c.rtde_port);
    options.dashboard_port = static_cast<std::uint16_t>(c.dashboard_port);
    options.script_port = static_cast<std::uint16_t>(c.script_port);
    options.control_rate_hz = 1.0 / cell.control_period_s;
    options.servoj_lookahead_s = c.servoj_lookahead_s;
    options.servoj_gain = c.servoj_gain;
    options.robot_watchdog_s = c.robot_watchdog_s;
    options.connect_timeout_s = c.connect_timeout_s;
    options.power_on = c.power_on;
    ur_connection = std::make_shared<ur::UrConnection>("arm", options, signal);
    arm = std::make_shared<ur::UrArm>("arm", cell.arm_info, ur_connection);
    clock = std::make_shared<RealTimeClock>(
        RealTimeClockOptions{cell.control_period_s, cell.watchdog_s,
                             fmt::format("arm (ur {}:{})", c.host, c.rtde_port), signal});
  } else if (arm_config.backend == "abb") {
    const scenario::AbbBackendConfig& c = arm_config.abb;
    auto signal = std::make_shared<PacketSignal>();
    abb::AbbOptions options;
    options.host = c.host;
    options.rws_port = static_cast<std::uint16_t>(c.rws_port);
    options.egm_port = static_cast<std::uint16_t>(c.egm_port);
    options.user = c.user;
    options.password = c.password;
    options.rapid_task = c.rapid_task;
    options.rapid_module = c.rapid_module;
    options.control_rate_hz = 1.0 / cell.control_period_s;
    options.connect_timeout_s = c.connect_timeout_s;
    options.egm_watchdog_s = c.egm_watchdog_s;
    options.comm_timeout_s = c.comm_timeout_s;
    options.flange_pose = cell.flange_pose;
    abb_connection = std::make_shared<abb::AbbConnection>("arm", options, signal);
    arm = std::make_shared<abb::AbbArm>("arm", cell.arm_info, abb_connection);
    clock = std::make_shared<RealTimeClock>(RealTimeClockOptions{
        cell.control_period_s, cell.watchdog_s,
        fmt::format("arm (abb {}, EGM on UDP {})", c.host, c.egm_port), signal});
  } else if (arm_config.backend == "replay") {
    auto parts = replay::make_replay_arm(arm_config.replay, replay_context(cell));
    clock = parts.clock;
    arm = parts.arm;
  } else {  // mock_rt
    auto signal = std::make_shared<PacketSignal>();
    arm = std::make_shared<mock::StreamingMockArm>(
        "arm", cell.arm_info, cell.q_initial_rad, stream_rate_hz(arm_config.mock_rt, cell),
        faults(arm_config.mock_rt), signal, cell.flange_pose);
    clock = std::make_shared<RealTimeClock>(
        RealTimeClockOptions{cell.control_period_s, cell.watchdog_s, "arm (mock_rt)", signal});
  }

  const auto make_sensor = [&](const std::string& name) -> std::shared_ptr<ForceSensor> {
    const scenario::DeviceConfig& c = device_config(devices, name);
    if (c.backend == "sim") return out.sim->force_sensor(name);
    if (c.backend == "ur") return std::make_shared<ur::UrToolForce>(name, ur_connection);
    if (c.backend == "serial") {
      return std::make_shared<serial::SerialForceSensor>(
          name, serial_options(c.serial, name == "plate" ? "plate" : "tool0"));
    }
    if (c.backend == "abb") return std::make_shared<abb::AbbForceSensor>(name, abb_connection);
    if (c.backend == "replay") return replay::make_replay_force_sensor(name, c.replay, clock);
    if (c.backend == "mock") {
      auto s = std::make_shared<mock::MockForceSensor>(name, mock_sensor_info(name), clock);
      s->set_force(vec3(c.mock.force_N));
      return s;
    }
    return std::make_shared<mock::StreamingMockForceSensor>(
        name, mock_sensor_info(name), vec3(c.mock_rt.force_N), stream_rate_hz(c.mock_rt, cell),
        faults(c.mock_rt));
  };
  std::shared_ptr<ForceSensor> tool_force;
  for (const std::string& name : cell.force_sensors) {
    if (name == "tool_force") tool_force = make_sensor(name);
  }
  out.rig = std::make_unique<Rig>(clock, arm, tool_force);
  out.rig->set_backend_name("arm", arm_config.backend);
  for (const std::string& name : cell.force_sensors) {
    if (name == "tool_force") {
      out.rig->set_backend_name(name, devices.tool_force.backend);
      continue;
    }
    if (auto s = make_sensor(name)) {
      out.rig->add_force_sensor(name, s);
      out.rig->set_backend_name(name, device_config(devices, name).backend);
    }
  }
  if (!cell.fingerprint_sensor_ids.empty()) {
    const scenario::DeviceConfig& c = devices.fingerprint;
    if (c.backend == "sim") {
      out.rig->set_fingerprint(out.sim->fingerprint());
    } else {
      out.rig->set_fingerprint(std::make_shared<command::CommandFingerprintSensor>(
          "fingerprint", command::CommandFingerprintConfig{
                             c.command.program, c.command.args, cell.fingerprint_sensor_ids,
                             c.command.timeout_s, cell.fingerprint_work_dir}));
    }
    out.rig->set_backend_name("fingerprint", c.backend);
  }
  return out;
}

}  // namespace testbed::hal::backends
