// testbed: runs scenario files headless in sim (and, with a backend change, on hardware).
#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <csignal>

#include "app/backends_command.h"
#include "app/console_command.h"
#include "app/force_study_command.h"
#include "app/run_command.h"
#include "app/stop_on_signal.h"
#include "app/sweep_command.h"
#include "app/virtual_abb_command.h"
#include "app/virtual_command.h"
#include "app/virtual_sensor_command.h"
#include "scenario/json_schema.h"
#include "sweep/sweep_file.h"

#ifndef TESTBED_VERSION
#define TESTBED_VERSION "0.0.0"
#endif

namespace {

// An empty --out would fall back to the default folder (renders/<name>/) and clear what an
// earlier run left there: refused instead, as any bad input.
const CLI::Validator kNonEmptyFolder(
    [](std::string& value) {
      return value.empty() ? std::string(
                                 "an empty folder name (give a folder, or leave --out out "
                                 "for the default)")
                           : std::string();
    },
    "DIR");

}  // namespace

int main(int argc, char** argv) {
  using namespace testbed::app;
  // A file-size limit (RLIMIT_FSIZE) fails a write as a full disk does: the run ends with its
  // I/O error and its files, not killed by the signal's default action.
  std::signal(SIGXFSZ, SIG_IGN);
  // The terminal closed, or the console that started this run died: stop as for Ctrl-C, with
  // the output sent to /dev/null (app/stop_on_signal.h).
  install_hangup_handler();
  CLI::App cli{"testbed: a physics-simulation testbed with a hardware-in-the-loop swap"};
  cli.set_version_flag("--version", std::string("testbed ") + TESTBED_VERSION);
  cli.require_subcommand(1);
  cli.footer(
      "Examples:\n"
      "  testbed run scenarios/demo.yaml                 # the UR5 draws a square, with video\n"
      "  testbed run scenarios/ur5_lines_ik.yaml --no-render --set controller.type=ik\n"
      "  testbed validate scenarios/irb120_force_step.yaml --set control.rate_hz=250\n"
      "  testbed force-study                             # seed 2: Table 3.1 and its report\n"
      "  testbed sweep run scenarios/sweeps/force_stiffness.yaml --jobs 2\n"
      "Each command has --help. Exit codes: 0 done, 2 bad input, 3 safety stop, 4 hardware or\n"
      "connection fault, 5 some sweep runs failed, 6 a file could not be written, 130\n"
      "interrupted.");

  RunRequest run;
  CLI::App* run_cmd = cli.add_subcommand("run", "Run a scenario (sim: headless, with renders)");
  run_cmd->add_option("scenario", run.scenario_file, "Scenario file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir, "Output folder (default: renders/<scenario name>)")
      ->check(kNonEmptyFolder);
  run_cmd->add_option("--set", run.overrides,
                      "Override a value: key.path=value (repeatable), e.g. control.rate_hz=250");
  run_cmd->add_flag("--no-render", run.no_render, "Skip the offscreen renders (PNG/MP4)");
  run_cmd->add_option("--seed", run.seed, "Random seed (overrides the scenario's seed)");
  run_cmd->footer(
      "Example: testbed run scenarios/demo.yaml --out /tmp/demo --set control.rate_hz=250\n"
      "Writes log.csv, metrics.json, report.html (and ink.csv, paper.png, videos) to --out.");

  std::filesystem::path validate_file;
  std::vector<std::string> validate_overrides;
  CLI::App* validate_cmd =
      cli.add_subcommand("validate", "Check a scenario (and its model) without running it");
  validate_cmd->add_option("scenario", validate_file, "Scenario or sweep file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  validate_cmd->add_option("--set", validate_overrides, "Override a value: key.path=value");
  validate_cmd->footer(
      "Example: testbed validate scenarios/ur5_lines_ik.yaml --set task.lines.spacing_m=0.08");

  std::filesystem::path report_dir;
  CLI::App* report_cmd =
      cli.add_subcommand("report", "Write report.html and plots of a run folder");
  report_cmd->add_option("run_dir", report_dir, "Run folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  report_cmd->footer("Example: testbed report renders/demo");

  std::vector<std::filesystem::path> compare_dirs;
  std::filesystem::path compare_out = "renders/comparison";
  CLI::App* compare_cmd =
      cli.add_subcommand("compare", "Put several runs side by side (table and plots)");
  compare_cmd->add_option("run_dirs", compare_dirs, "Run folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  compare_cmd->add_option("--out", compare_out, "Output folder (default: renders/comparison)")
      ->check(kNonEmptyFolder);
  compare_cmd->footer(
      "Example: testbed compare renders/ur5_lines_ik renders/ur5_lines_rr renders/ur5_lines_jt");

  ForceStudyRequest study;
  CLI::App* study_cmd = cli.add_subcommand(
      "force-study", "Seed 2 in one command: identification, four controllers, Table 3.1, report");
  study_cmd->add_option("--scenarios", study.scenarios_dir, "Folder of the irb120_* scenarios")
      ->check(CLI::ExistingDirectory);
  study_cmd->add_option("--out", study.out_dir, "Output folder (default: renders/force_study)")
      ->check(kNonEmptyFolder);
  study_cmd->footer("Example: testbed force-study --out /tmp/study   (about 25 s)");

  SweepRequest sweep;
  CLI::App* sweep_cmd = cli.add_subcommand(
      "sweep", "Many runs of one scenario from a sweep file: plan, run, submit to Slurm, collect");
  sweep_cmd->require_subcommand(1);
  sweep_cmd->footer(
      "Example: testbed sweep plan scenarios/sweeps/force_stiffness.yaml; sweep run ... --jobs 2;\n"
      "sweep collect ... (results.csv, report.html). The file format: docs/sweeps.md.");
  const auto sweep_sub = [&](const char* name, const char* help) {
    CLI::App* c = sweep_cmd->add_subcommand(name, help);
    c->add_option("sweep_file", sweep.sweep_file, "Sweep file (YAML)")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--out", sweep.out_dir, "Output folder (default: the sweep file's out:)")
        ->check(kNonEmptyFolder);
    return c;
  };
  CLI::App* sweep_plan_cmd =
      sweep_sub("plan", "List the runs (index, overrides) and check every run's scenario");
  CLI::App* sweep_run_cmd =
      sweep_sub("run", "Run every unfinished run on this machine, N processes at a time");
  sweep_run_cmd->add_option("--jobs,-j", sweep.jobs, "Runs at a time (default: the cores)")
      ->check(CLI::PositiveNumber);
  CLI::App* sweep_one_cmd =
      sweep_sub("run-one", "Run one run of the sweep (what each Slurm array task does)");
  sweep_one_cmd->add_option("--index", sweep.index, "Run index (0-based)")->required();
  CLI::App* sweep_submit_cmd =
      sweep_sub("submit", "Submit the unfinished runs as a Slurm array job (sbatch)");
  bool slurm_flag = false;
  sweep_submit_cmd->add_flag("--slurm", slurm_flag, "Submit to Slurm (the one scheduler)")
      ->required();
  sweep_submit_cmd->add_option("--partition", sweep.slurm.partition, "Slurm partition");
  sweep_submit_cmd->add_option("--time", sweep.slurm.time, "Time limit per task (e.g. 10:00)");
  sweep_submit_cmd->add_option("--max-parallel", sweep.slurm.max_parallel,
                               "Array tasks running at once (%K)");
  sweep_submit_cmd->add_flag("--dry-run", sweep.dry_run, "Print the batch script, submit nothing");
  CLI::App* sweep_collect_cmd =
      sweep_sub("collect", "Write results.csv and report.html from the finished runs");

  VirtualUrRequest vur;
  CLI::App* virtual_cmd =
      cli.add_subcommand("virtual", "Serve a simulated cell on a real robot's protocols");
  virtual_cmd->require_subcommand(1);
  CLI::App* virtual_ur_cmd = virtual_cmd->add_subcommand(
      "ur", "The UR5 cell as a UR controller: RTDE, dashboard, primary/secondary (URScript)");
  virtual_ur_cmd->add_option("--host", vur.host, "Address to serve on (default 127.0.0.1)");
  virtual_ur_cmd->add_option("--rtde-port", vur.rtde_port, "RTDE port (0: a free one)");
  virtual_ur_cmd->add_option("--dashboard-port", vur.dashboard_port, "Dashboard port");
  virtual_ur_cmd->add_option("--primary-port", vur.primary_port, "Primary interface port");
  virtual_ur_cmd->add_option("--secondary-port", vur.secondary_port, "Secondary interface port");
  virtual_ur_cmd->add_option("--version", vur.version, "e-series (500 Hz) or cb3 (125 Hz)");
  virtual_ur_cmd->add_option("--programs", vur.programs_dir, "The robot's programs folder");
  virtual_ur_cmd->add_option("--out", vur.out_dir, "Run folder (log.csv, ink.csv, paper.png)")
      ->check(kNonEmptyFolder);
  virtual_ur_cmd->add_option("--scenario", vur.scenario_file, "The cell's scenario file");
  virtual_ur_cmd->add_option("--set", vur.overrides, "key.path=value, as for run");
  virtual_ur_cmd->add_option("--fault", vur.faults,
                             "KIND@SECONDS[:ARG] after the control program starts: drop@2:50, "
                             "delay@2:0.05, disconnect@3, protective_stop@3, estop@3, "
                             "power_off@3");
  virtual_ur_cmd->add_option("--control-file", vur.control_file,
                             "Faults appended to this file as lines (KIND[:ARG]) apply at once");
  virtual_ur_cmd->add_flag("--powered-off", vur.powered_off, "Boot powered off, brakes on");
  virtual_ur_cmd->add_flag("--render", vur.render, "Record the cameras' video in the run folder");
  virtual_ur_cmd->add_option("--duration", vur.duration_s, "Seconds to serve (0: until Ctrl-C)");
  virtual_ur_cmd->footer(
      "Example: testbed virtual ur & testbed run scenarios/ur5_lines_ik.yaml --set "
      "devices.arm.backend=ur --set devices.arm.ur.host=127.0.0.1");

  VirtualSensorRequest vsensor;
  CLI::App* virtual_sensor_cmd = virtual_cmd->add_subcommand(
      "sensor", "A serial force sensor on a pty: seed 2's Arduino or an OptoForce DAQ");
  virtual_sensor_cmd->add_option("--protocol", vsensor.protocol, "arduino or optoforce")
      ->check(CLI::IsMember({"arduino", "optoforce"}));
  virtual_sensor_cmd->add_option("--baud", vsensor.baud,
                                 "The device's speed (default: 115200 arduino, 1000000 optoforce)");
  virtual_sensor_cmd->add_option("--force-from", vsensor.force_from,
                                 "FILE.csv[:COLUMN]: time_s and a force column (name or index), "
                                 "e.g. a sim run's log.csv:plate_force_N");
  virtual_sensor_cmd->add_option("--constant", vsensor.constant_N, "A constant force (N)");
  virtual_sensor_cmd->add_option("--noise-N", vsensor.noise_sd_N, "Gaussian noise SD (N)");
  virtual_sensor_cmd
      ->add_option("--sensitivity", vsensor.sensitivity_counts_per_N,
                   "optoforce: counts per N, x y z (default 50 50 50)")
      ->expected(3);
  virtual_sensor_cmd->add_option("--fault", vsensor.faults,
                                 "KIND@SECONDS[:DURATION] from the host's first request: "
                                 "garbage@2, silent@2, unplug@2");
  virtual_sensor_cmd->add_option("--duration", vsensor.duration_s,
                                 "Seconds to serve (0: until Ctrl-C)");
  virtual_sensor_cmd->add_option("--seed", vsensor.seed, "Noise and garbage seed");
  virtual_sensor_cmd->footer(
      "Example: testbed virtual sensor --constant 2.5 & testbed run "
      "scenarios/irb120_force_step.yaml --set devices.plate.backend=serial --set "
      "devices.plate.serial.port=/dev/pts/N");
  testbed::console::ConsoleOptions console_options;
  CLI::App* console_cmd = cli.add_subcommand(
      "console", "The operator's web page: the rig, the scenarios, Start/Stop, live force");
  console_cmd->add_option("--host", console_options.host, "Address to serve on (127.0.0.1)");
  console_cmd->add_option("--port", console_options.port, "Port (0: a free one; default 8080)");
  console_cmd->add_option("--scenarios", console_options.scenarios_dir, "Scenarios folder")
      ->check(CLI::ExistingDirectory);
  console_cmd->add_option("--runs", console_options.runs_dir,
                          "Where runs go (default renders/console)");
  console_cmd->add_flag("--allow-remote", console_options.allow_remote,
                        "Allow a --host other than loopback (anyone with the token can move the "
                        "robot)");
  console_cmd->footer(
      "Example: testbed console   (prints the page's URL with its token; open it in a browser)");
  VirtualAbbRequest vabb;
  CLI::App* virtual_abb_cmd = virtual_cmd->add_subcommand(
      "abb", "The IRB120 cell as an ABB IRC5: Robot Web Services 1.0 and EGM (joint mode)");
  virtual_abb_cmd->add_option("--host", vabb.host, "Address to serve on (default 127.0.0.1)");
  virtual_abb_cmd->add_option("--rws-port", vabb.rws_port, "RWS (HTTP) port (0: a free one)");
  virtual_abb_cmd->add_option("--egm-port", vabb.pc_port,
                              "The PC's EGM UDP port: where EgmRobot goes (default 6510)");
  virtual_abb_cmd->add_option("--pc-host", vabb.pc_host, "The PC's address (default 127.0.0.1)");
  virtual_abb_cmd->add_option("--robot-egm-port", vabb.egm_port,
                              "The controller's own UDP port (default 0: a free one)");
  virtual_abb_cmd->add_option("--sample-rate-ms", vabb.sample_rate_ms,
                              "EGM sample period until RWS sets egm_sample_ms (default 4)");
  virtual_abb_cmd->add_option("--out", vabb.out_dir, "Run folder (log.csv, controller_log.txt)")
      ->check(kNonEmptyFolder);
  virtual_abb_cmd->add_option("--scenario", vabb.scenario_file, "The cell's scenario file");
  virtual_abb_cmd->add_option("--set", vabb.overrides, "key.path=value, as for run");
  virtual_abb_cmd->add_option("--fault", vabb.faults,
                              "KIND@SECONDS[:ARG] after RAPID starts: drop@2:50, delay@2:0.05, "
                              "silence@3, motors_off@3, rapid_stop@3, garbage@0");
  virtual_abb_cmd->add_option("--user", vabb.user, "RWS user (default \"Default User\")");
  virtual_abb_cmd->add_option("--password", vabb.password, "RWS password (default robotics)");
  virtual_abb_cmd->add_option("--duration", vabb.duration_s, "Seconds to serve (0: until Ctrl-C)");
  virtual_abb_cmd->footer(
      "Example: testbed virtual abb --rws-port 8080 & testbed run scenarios/irb120_hold.yaml --set "
      "devices.arm.backend=abb --set devices.arm.abb.host=127.0.0.1 --set "
      "devices.arm.abb.rws_port=8080 --set devices.tool_force.backend=abb --set "
      "devices.wrist.backend=abb --set devices.plate.backend=mock");

  CLI::App* backends_cmd = cli.add_subcommand(
      "backends", "List the HAL backends a scenario's devices can use, with their keys");
  backends_cmd->footer(
      "Example: testbed run scenarios/demo.yaml --set task.type=hold "
      "--set devices.arm.backend=mock_rt --set devices.tool_force.backend=mock");
  CLI::App* schema_cmd = cli.add_subcommand(
      "schema", "Print the scenario schema as JSON Schema (every key: type, unit, default)");
  schema_cmd->footer(
      "Example: testbed schema > scenario.schema.json; scenario files name it on their first "
      "line\n(# yaml-language-server: $schema=scenario.schema.json) so editors complete and "
      "check keys.");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" with exit code 0 in CLI11; real ones become 2.
    const int code = cli.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  if (*run_cmd) return run_command(run);
  if (*validate_cmd) {
    if (validate_overrides.empty() && testbed::sweep::looks_like_sweep_file(validate_file)) {
      return sweep_validate_command(validate_file);
    }
    return validate_command(validate_file, validate_overrides);
  }
  if (*sweep_plan_cmd) return sweep_plan_command(sweep);
  if (*sweep_run_cmd) return sweep_run_command(sweep);
  if (*sweep_one_cmd) return sweep_run_one_command(sweep);
  if (*sweep_submit_cmd) return sweep_submit_command(sweep);
  if (*sweep_collect_cmd) return sweep_collect_command(sweep);
  if (*report_cmd) return report_command(report_dir);
  if (*compare_cmd) return compare_command(compare_dirs, compare_out);
  if (*study_cmd) return force_study_command(study);
  if (*backends_cmd) return backends_command();
  if (*console_cmd) return console_command(console_options);
  if (*virtual_ur_cmd) return virtual_ur_command(vur);
  if (*virtual_sensor_cmd) return virtual_sensor_command(vsensor);
  if (*virtual_abb_cmd) return virtual_abb_command(vabb);
  if (*schema_cmd) {
    fmt::print("{}", testbed::scenario::scenario_json_schema());
    return 0;
  }
  return kExitBadInput;
}
