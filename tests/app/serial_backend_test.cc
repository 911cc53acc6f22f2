// The `serial` backend end to end: the force sensor through a pty against `testbed virtual
// sensor` (a child process, as a user runs it), both protocols; a mixed rig (sim arm, serial
// plate sensor) running the force step; every injected fault and each bad input ending in exit 4
// with the device and port named and the log on disk.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>
#include <thread>

#include "hal/serial/serial_force_sensor.h"
#include "net/serial_port.h"
#include "tests/app/run_helpers.h"
#include "tests/app/virtual_sensor_process.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;
using hal::serial::SerialForceSensor;
using hal::serial::SerialSensorOptions;

SerialSensorOptions arduino_options(const std::string& port) {
  SerialSensorOptions o;
  o.port = port;
  o.protocol = "arduino";
  o.baud = 115200;
  o.request_rate_hz = 200.0;
  o.timeout_s = 5.0;  // a loaded CI machine; the timing is a benchmark figure
  return o;
}

SerialSensorOptions optoforce_options(const std::string& port, bool zero) {
  SerialSensorOptions o;
  o.port = port;
  o.protocol = "optoforce";
  o.baud = 1000000;
  o.rate_hz = 1000.0;
  o.filter_hz = 0.0;  // none
  o.zero = zero;
  o.sensitivity_counts_per_N = {50.0, 50.0, 40.0};
  o.timeout_s = 5.0;
  return o;
}

// Readings after `n` good frames arrived (bounded: up to 10 s).
std::vector<hal::ForceReading> collect(SerialForceSensor& s, int n) {
  std::vector<hal::ForceReading> out;
  double last_t = -1.0;
  for (int i = 0; i < 5000 && static_cast<int>(out.size()) < n; ++i) {
    hal::ForceReading r;
    EXPECT_TRUE(s.read(r)) << s.last_error();
    if (r.t_s != last_t) out.push_back(r);
    last_t = r.t_s;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return out;
}

TEST(SerialSensor, ArduinoReadsTheConstantToItsFiveDecimals) {
  VirtualSensorProcess device(out_dir("serial_arduino_constant"),
                              {"--protocol", "arduino", "--constant", "3.14159265"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialForceSensor sensor("plate", arduino_options(device.port));
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  ASSERT_TRUE(sensor.activate());
  const auto readings = collect(sensor, 20);
  ASSERT_EQ(readings.size(), 20u);
  for (const auto& r : readings) {
    EXPECT_NEAR(r.force_N.z(), 3.14159, 1e-9);  // the line "3.14159"
    EXPECT_EQ(r.force_N.x(), 0.0);
  }
  EXPECT_EQ(sensor.bad_frames(), 0);
  EXPECT_EQ(sensor.info().axes, 1);
  sensor.deactivate();
  sensor.cleanup();
}

TEST(SerialSensor, ArduinoAxisSignFlipsTheNormal) {
  VirtualSensorProcess device(out_dir("serial_arduino_sign"),
                              {"--protocol", "arduino", "--constant", "2.5"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialSensorOptions o = arduino_options(device.port);
  o.axis_sign = -1.0;
  SerialForceSensor sensor("plate", o);
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  const auto readings = collect(sensor, 5);
  ASSERT_FALSE(readings.empty());
  EXPECT_DOUBLE_EQ(readings.back().force_N.z(), -2.5);
}

TEST(SerialSensor, ArduinoServesTheScriptedProfileAndNothingElse) {
  // A step profile from a CSV with a named column: every reading must be one of its values
  // (sample-and-hold, 5 decimals), and the readings must walk through several of them.
  const fs::path dir = out_dir("serial_arduino_profile");
  fs::create_directories(dir);
  std::ofstream(dir / "profile.csv") << "t_s,other,plate_force_N\n"
                                        "0.0,9,1.000001\n0.3,9,2.5\n0.6,9,-1.25\n0.9,9,4.123456\n";
  VirtualSensorProcess device(dir, {"--protocol", "arduino", "--force-from",
                                    (dir / "profile.csv").string() + ":plate_force_N"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialForceSensor sensor("plate", arduino_options(device.port));
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  const std::vector<double> profile = {1.000001, 2.5, -1.25, 4.123456};
  std::set<int> seen;
  for (int i = 0; i < 1000 && seen.size() < profile.size(); ++i) {
    hal::ForceReading r;
    ASSERT_TRUE(sensor.read(r));
    bool matched = false;
    for (std::size_t k = 0; k < profile.size(); ++k) {
      if (std::abs(r.force_N.z() - profile[k]) <= 0.5e-5 + 1e-12) {
        matched = true;
        seen.insert(static_cast<int>(k));
      }
    }
    EXPECT_TRUE(matched) << r.force_N.z();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(seen.size(), profile.size());
}

TEST(SerialSensor, ABurstOfBadFramesIsCountedAndSkippedNeverRead) {
  // 0.1 s of malformed lines (about 20 at 200 requests/s, over the limit of 10 only if it were
  // one run; the limit here is 1000): counted, and no reading is anything but the constant.
  VirtualSensorProcess device(
      out_dir("serial_arduino_burst"),
      {"--protocol", "arduino", "--constant", "0.75", "--fault", "garbage@0.3:0.1"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialSensorOptions o = arduino_options(device.port);
  o.max_bad_frames_in_row = 1000;
  SerialForceSensor sensor("plate", o);
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  ASSERT_TRUE(sensor.activate());
  for (int i = 0; i < 2000 && (sensor.bad_frames() == 0 || sensor.good_frames() < 150); ++i) {
    hal::ForceReading r;
    ASSERT_TRUE(sensor.read(r)) << sensor.last_error();
    ASSERT_DOUBLE_EQ(r.force_N.z(), 0.75);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_GT(sensor.bad_frames(), 0);
  EXPECT_GE(sensor.good_frames(), 150);
  EXPECT_EQ(sensor.state(), hal::LifecycleState::active);
}

TEST(SerialSensor, OptoForceReadsCountsOverSensitivity) {
  // 1.234 N x 40 counts/N = 49.36 -> 49 counts on the wire -> 49 / 40 = 1.225 N.
  VirtualSensorProcess device(
      out_dir("serial_optoforce_constant"),
      {"--protocol", "optoforce", "--constant", "1.234", "--sensitivity", "50", "50", "40"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialForceSensor sensor("wrist", optoforce_options(device.port, false));
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  const auto readings = collect(sensor, 50);
  ASSERT_EQ(readings.size(), 50u);
  for (const auto& r : readings) {
    EXPECT_DOUBLE_EQ(r.force_N.z(), 49.0 / 40.0);
    EXPECT_LE(std::abs(r.force_N.z() - 1.234), 1.0 / 40.0);  // within one count
    EXPECT_EQ(r.force_N.x(), 0.0);
  }
  EXPECT_EQ(sensor.info().axes, 3);
  EXPECT_EQ(sensor.bad_frames(), 0);
}

TEST(SerialSensor, OptoForceZeroTaresTheDaq) {
  VirtualSensorProcess device(out_dir("serial_optoforce_zero"),
                              {"--protocol", "optoforce", "--constant", "7.5"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialForceSensor sensor("wrist", optoforce_options(device.port, true));
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  const auto readings = collect(sensor, 10);
  ASSERT_FALSE(readings.empty());
  EXPECT_EQ(readings.back().force_N.z(), 0.0);
}

// --- the loop: a sim arm with a serial plate sensor (hardware in the loop) ---

// The force step closes its loop on the wrist (simulated contact): the run is the physical
// force step, while the plate column of its log is what the serial device served.
std::string mixed_rig_args(const std::string& port, const fs::path& out) {
  return "run " + scenario("irb120_force_step.yaml") +
         " --no-render --set task.force.sensor=wrist --set devices.plate.backend=serial"
         " --set devices.plate.serial.port=" +
         port + " --set devices.plate.serial.timeout_s=2 --out " + out.string();
}

// The values of one column of a log.csv.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  std::istringstream in(read_file(csv));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) header.push_back(c);
  }
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end()) return {};
  const auto index = static_cast<std::size_t>(it - header.begin());
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string c;
    for (std::size_t k = 0; std::getline(ss, c, ','); ++k) {
      if (k == index) out.push_back(std::stod(c));
    }
  }
  return out;
}

TEST(SerialMixedRig, ForceStepRunsWithTheSerialPlateAndLogsWhatTheDeviceServed) {
  const fs::path out = out_dir("serial_mixed_rig");
  VirtualSensorProcess device(out, {"--protocol", "arduino", "--constant", "2.71828"});
  ASSERT_TRUE(device.ready()) << device.output();
  const RunResult run = run_testbed(mixed_rig_args(device.port, out / "run"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<double> plate = column(out / "run" / "log.csv", "plate_force_N");
  ASSERT_GT(plate.size(), 100u);
  for (double f : plate) ASSERT_NEAR(f, 2.71828, 1e-9);
  // The simulated plate under the probe felt the step; the serial one did not: different
  // columns, as they should be.
  const std::vector<double> plate_true = column(out / "run" / "log.csv", "plate_force_true_N");
  ASSERT_EQ(plate_true.size(), plate.size());
  EXPECT_GT(*std::max_element(plate_true.begin(), plate_true.end()), 3.0);
}

TEST(SerialMixedRig, OptoForcePlateLogsCountsOverSensitivityOnEveryRow) {
  // 1.234 N served as round(1.234 x 40) = 49 counts: the loop's plate force is 49 / 40 N.
  const fs::path out = out_dir("serial_mixed_rig_optoforce");
  VirtualSensorProcess device(
      out, {"--protocol", "optoforce", "--constant", "1.234", "--sensitivity", "50", "50", "40"});
  ASSERT_TRUE(device.ready()) << device.output();
  const RunResult run = run_testbed(
      mixed_rig_args(device.port, out / "run") +
      " --set devices.plate.serial.protocol=optoforce --set devices.plate.serial.zero=false"
      " --set devices.plate.serial.sensitivity_counts_per_N=[50,50,40]");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::vector<double> plate = column(out / "run" / "log.csv", "plate_force_N");
  ASSERT_GT(plate.size(), 100u);
  for (double f : plate) ASSERT_DOUBLE_EQ(f, 49.0 / 40.0);
}

TEST(SerialSensor, ServesASimRunsPlateForceFromItsLog) {
  // The plate force of a sim run (its log.csv) streamed by the virtual sensor: every reading is
  // one of the log's values to the line's 5 decimals, and they walk through the log (the noisy
  // load cell gives a new value every sample).
  const fs::path out = out_dir("serial_from_sim_log");
  const RunResult sim = run_testbed("run " + scenario("irb120_force_step.yaml") +
                                    " --no-render --out " + (out / "sim").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  std::vector<double> logged = column(out / "sim" / "log.csv", "plate_force_N");
  logged.erase(std::remove_if(logged.begin(), logged.end(), [](double v) { return std::isnan(v); }),
               logged.end());
  ASSERT_GT(logged.size(), 100u);
  std::sort(logged.begin(), logged.end());
  VirtualSensorProcess device(out, {"--protocol", "arduino", "--force-from",
                                    (out / "sim" / "log.csv").string() + ":plate_force_N"});
  ASSERT_TRUE(device.ready()) << device.output();
  SerialForceSensor sensor("plate", arduino_options(device.port));
  ASSERT_TRUE(sensor.configure()) << sensor.last_error();
  const auto readings = collect(sensor, 200);
  ASSERT_EQ(readings.size(), 200u);
  std::set<double> distinct;
  for (const auto& r : readings) {
    const double f = r.force_N.z();
    const auto it = std::lower_bound(logged.begin(), logged.end(), f - 0.5e-5 - 1e-12);
    ASSERT_TRUE(it != logged.end() && std::abs(*it - f) <= 0.5e-5 + 1e-12) << f;
    distinct.insert(f);
  }
  EXPECT_GT(distinct.size(), 20u);
}

struct FaultCase {
  const char* name;
  const char* protocol;
  const char* fault;
  const char* cause;  // in the run's message
};
void PrintTo(const FaultCase& c, std::ostream* os) { *os << c.name; }

class SerialFaults : public ::testing::TestWithParam<FaultCase> {};

TEST_P(SerialFaults, EndInExit4WithTheCauseNamedAndTheLogKept) {
  const FaultCase c = GetParam();
  const fs::path out = out_dir(std::string("serial_fault_") + c.name);
  VirtualSensorProcess device(out,
                              {"--protocol", c.protocol, "--constant", "1.5", "--fault", c.fault});
  ASSERT_TRUE(device.ready()) << device.output();
  // A long hold so the fault lands while the loop runs, however fast the sim runs.
  const RunResult run =
      run_testbed(mixed_rig_args(device.port, out / "run") +
                  " --set task.force.control_s=600 --set duration_s=700 --set "
                  "devices.plate.serial.timeout_s=1 --set devices.plate.serial.protocol=" +
                  c.protocol + " --set devices.plate.serial.sensitivity_counts_per_N=[50,50,50]");
  EXPECT_EQ(run.exit_code, 4) << run.output;
  const std::string prefix = "plate (serial " + device.port + "): ";
  const std::size_t at = run.output.find(prefix);
  ASSERT_NE(at, std::string::npos) << run.output;
  const std::string message = run.output.substr(at + prefix.size());
  EXPECT_NE(message.find(c.cause), std::string::npos) << run.output;
  if (std::string(c.cause) == " bad frames in a row") {
    EXPECT_GE(std::stoi(message), 10) << run.output;  // max_bad_frames_in_row's default
  }
  EXPECT_TRUE(fs::exists(out / "run" / "log.csv"));
  EXPECT_GT(column(out / "run" / "log.csv", "plate_force_N").size(), 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Serial, SerialFaults,
    // The reader counts a whole read's bad frames at once, so the count in the message is the
    // limit (10) or more, depending on how much garbage one read brought.
    ::testing::Values(FaultCase{"garbage", "arduino", "garbage@1", " bad frames in a row"},
                      FaultCase{"silent", "arduino", "silent@1", "no good frame for"},
                      FaultCase{"unplug", "arduino", "unplug@1", "the port hung up"},
                      FaultCase{"optoforce_garbage", "optoforce", "garbage@1",
                                " bad frames in a row"},
                      FaultCase{"optoforce_silent", "optoforce", "silent@1", "no good frame for"},
                      FaultCase{"optoforce_unplug", "optoforce", "unplug@1", "the port hung up"}));

// --- bad input: nothing moves ---

TEST(SerialBadInput, AMissingPortIsNamed) {
  const fs::path out = out_dir("serial_missing_port");
  const RunResult run = run_testbed(mixed_rig_args("/dev/ttyNONEXISTENT9", out));
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_NE(run.output.find("plate (serial /dev/ttyNONEXISTENT9): /dev/ttyNONEXISTENT9: no such "
                            "port"),
            std::string::npos)
      << run.output;
}

TEST(SerialBadInput, ABusyPortIsNamed) {
  const fs::path out = out_dir("serial_busy_port");
  VirtualSensorProcess device(out, {"--protocol", "arduino", "--constant", "1"});
  ASSERT_TRUE(device.ready()) << device.output();
  const net::SerialPort holder = net::SerialPort::open(device.port, 115200);
  const RunResult run = run_testbed(mixed_rig_args(device.port, out / "run"));
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_NE(run.output.find("plate (serial " + device.port + "): " + device.port + ": busy"),
            std::string::npos)
      << run.output;
}

TEST(SerialBadInput, ADeviceThatDoesNotAnswerAtTheBaudRateIsNamed) {
  const fs::path out = out_dir("serial_wrong_baud");
  VirtualSensorProcess device(out, {"--protocol", "arduino", "--constant", "1"});
  ASSERT_TRUE(device.ready()) << device.output();
  const RunResult run = run_testbed(mixed_rig_args(device.port, out / "run") +
                                    " --set devices.plate.serial.baud=9600");
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_NE(run.output.find("plate (serial " + device.port + "): no answer at 9600 baud"),
            std::string::npos)
      << run.output;
}

TEST(SerialBadInput, ASerialDeviceWithoutAPortIsBadInput) {
  const RunResult run = run_testbed("validate " + scenario("irb120_force_step.yaml") +
                                    " --set devices.plate.backend=serial");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("devices.plate.serial.port"), std::string::npos) << run.output;
}

TEST(SerialBadInput, AnOptoForceRateTheDaqHasNotGotIsBadInput) {
  const RunResult run = run_testbed(
      "validate " + scenario("irb120_force_step.yaml") +
      " --set devices.plate.backend=serial --set devices.plate.serial.port=/dev/ttyUSB0"
      " --set devices.plate.serial.protocol=optoforce --set devices.plate.serial.rate_hz=500"
      " --set devices.plate.serial.sensitivity_counts_per_N=[50,50,40]");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("devices.plate.serial.rate_hz"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("500 Hz"), std::string::npos) << run.output;
}

TEST(SerialBadInput, AnOptoForceWithoutItsSensitivityIsBadInput) {
  const RunResult run =
      run_testbed("validate " + scenario("irb120_force_step.yaml") +
                  " --set devices.wrist.backend=serial --set devices.wrist.serial.port=/dev/ttyUSB0"
                  " --set devices.wrist.serial.protocol=optoforce");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("devices.wrist.serial.sensitivity_counts_per_N"), std::string::npos)
      << run.output;
}

TEST(VirtualSensorBadInput, AnUnknownFaultIsNamed) {
  const RunResult run = run_testbed("virtual sensor --fault melt@2 --duration 1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("no fault 'melt'"), std::string::npos) << run.output;
}

TEST(VirtualSensorBadInput, AMissingProfileFileIsNamed) {
  const RunResult run =
      run_testbed("virtual sensor --force-from /nonexistent/log.csv:plate_force_N");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("/nonexistent/log.csv: cannot open"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace testbed::app_test
