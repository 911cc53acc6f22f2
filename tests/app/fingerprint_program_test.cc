// The fingerprint test programs end to end (task.type: fingerprint_program): bad programs are
// errors naming the step before anything moves; a run's captures follow the contact mechanics
// (thesis figure 4.19: a firmer press, a larger and sharper print); a stop during the run keeps
// the captures made before it; the same scenario gives the same files.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <vector>

#include <mujoco/mujoco.h>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

// The shipped programs' cell, with a program of the test's own.
std::string fingerprint_scenario(const std::string& program, const std::string& extra = "") {
  // The sim's sensor noise, unless the arm is not simulated (world: is sim only) or the test
  // gives its own world.
  const std::string world = extra.find("arm: {backend: mock}") == std::string::npos &&
                                    extra.find("world:") == std::string::npos
                                ? "world:\n  sensors:\n    wrist: {noise_variance_N2: 0.0004, "
                                  "delay_samples: 1}\n"
                                : "";
  return R"(name: fp_test
cell: irb120_fingerprint
seed: 3
duration_s: 60
control: {rate_hz: 250}
tool: {tip_offset_m: [0, 0, 0.08], spring_stiffness_N_m: 2000, spring_preload_N: 0,
       travel_m: 0.012, tip_mass_kg: 0.01}
force_controller:
  type: pid
  pid: {p: 0.015, i: 0.00011}
safety: {max_tool_force_N: 20}
outputs: {render: {enabled: false}}
)" + world +
         extra + R"(task:
  type: fingerprint_program
  fingerprint:
    force_N: 5
    program:
)" + program;
}

struct CaptureRow {
  std::string sensor;
  double ref_N = 0, true_N = 0, area_mm2 = 0, sharpness = 0;
  std::string file;
};

std::vector<CaptureRow> read_captures(const fs::path& dir) {
  std::ifstream in(dir / "captures.csv");
  std::string line;
  std::getline(in, line);
  std::vector<CaptureRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    if (c.size() < 17) continue;
    rows.push_back(
        {c[1], std::stod(c[5]), std::stod(c[7]), std::stod(c[14]), std::stod(c[15]), c[16]});
  }
  return rows;
}

void expect_bad_program(const std::string& name, const std::string& yaml,
                        const std::string& message, const std::string& extra = "") {
  const fs::path f = write_scenario(name, fingerprint_scenario(yaml, extra));
  const fs::path dir = out_dir(name);
  const RunResult r = run_testbed("run " + f.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(f.string() + ":"), std::string::npos) << "names the file: " << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "nothing moves, nothing is written";
}

TEST(FingerprintProgram, BadStepsAreErrorsNamingTheStepBeforeAnythingMoves) {
  expect_bad_program("fp_unknown_sensor", "      - move_to: phone_x\n",
                     "task.fingerprint.program[0].move_to.sensor: no sensor 'phone_x' on the "
                     "bench (it has: jig, fpc_phone, ome_phone, ref_board)");
  expect_bad_program(
      "fp_force_limit",
      "      - move_to: jig\n      - approach\n      - press: {force_N: 25, until: capture}\n"
      "      - release\n",
      "task.fingerprint.program[2].press.force_N: 25 N is not below the force limit");
  expect_bad_program("fp_off_window",
                     "      - move_to: jig\n      - approach\n      - press: {hold_s: 0.1}\n"
                     "      - offset: {dx_m: 0.004}\n      - offset: {dx_m: 0.004}\n"
                     "      - release\n",
                     "task.fingerprint.program[4].offset.dx_m: the probe would leave jig's "
                     "window: 8.0 mm from its centre along x, the window reaches 5.0 mm");
  expect_bad_program("fp_order", "      - move_to: jig\n      - press: {until: capture}\n",
                     "task.fingerprint.program[1].press: press needs an approach (contact) first");
  expect_bad_program("fp_unknown_step", "      - move_to: jig\n      - squeeze\n",
                     "task.fingerprint.program[1]: unknown key 'squeeze'");
  expect_bad_program("fp_no_release", "      - move_to: jig\n      - approach\n",
                     "the program ends pressing on jig: end it with a release");
  // Out of reach: a bench sensor 0.9 m out, with a capture tool as the sensor (no model to
  // check the bench against: the IK alone finds it unreachable).
  expect_bad_program(
      "fp_unreachable",
      "      - move_to: far\n      - approach\n      - press: {until: capture}\n"
      "      - release\n    bench:\n      - {name: far, window_center_m: [0.9, 0.0, 0.1]}\n",
      "task.fingerprint.program[0].move_to: the robot cannot reach the transit height above far",
      "devices:\n  arm: {backend: mock}\n  tool_force: {backend: mock}\n  plate: {backend: "
      "mock}\n  wrist: {backend: mock}\n  fingerprint: {backend: command, command: {program: "
      "/bin/true}}\n");
}

// Nested repeats multiply: 1e5 x 1e5 presses were expanded one by one until std::bad_alloc
// (exit 134) or the machine's memory ran out. They are counted before anything is expanded.
TEST(FingerprintProgram, NestedRepeatsAreCountedBeforeTheyAreExpanded) {
  const std::string press_cycle =
      "                - approach\n                - press: {hold_s: 0.1}\n"
      "                - release\n";
  expect_bad_program("fp_nested_repeat",
                     "      - move_to: jig\n      - repeat:\n          times: 100000\n"
                     "          steps:\n            - repeat:\n                times: 100000\n"
                     "                steps:\n" +
                         press_cycle,
                     "task.fingerprint.program: the program expands to 3e+10 steps (1e+10 "
                     "presses) after every repeat and for_each_sensor, over the limit of 1000000 "
                     "(task.fingerprint.max_program_steps)");
  // Within the limit it compiles: 3 x 4 presses, 1 + 36 steps.
  const fs::path f = write_scenario(
      "fp_nested_small",
      fingerprint_scenario("      - move_to: jig\n      - repeat:\n          times: 3\n"
                           "          steps:\n            - repeat:\n                times: 4\n"
                           "                steps:\n" +
                           press_cycle));
  const RunResult r = run_testbed("validate " + f.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("12 presses"), std::string::npos) << r.output;
}

TEST(FingerprintProgram, QualityRisesWithForceAndTheForceAtCaptureIsWithinTwoPercent) {
  const fs::path f = write_scenario(
      "fp_forces", fingerprint_scenario("      - move_to: jig\n"
                                        "      - approach\n"
                                        "      - press: {force_N: 1, until: capture}\n"
                                        "      - press: {force_N: 2, until: capture}\n"
                                        "      - press: {force_N: 4, until: capture}\n"
                                        "      - press: {force_N: 6, until: capture}\n"
                                        "      - press: {force_N: 8, until: capture}\n"
                                        "      - press: {force_N: 10, until: capture}\n"
                                        "      - release\n"));
  const fs::path dir = out_dir("fp_forces");
  const RunResult r = run_testbed("run " + f.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<CaptureRow> rows = read_captures(dir);
  ASSERT_EQ(rows.size(), 6u);
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_TRUE(fs::exists(dir / rows[i].file)) << rows[i].file;
    EXPECT_NEAR(rows[i].true_N, rows[i].ref_N, 0.02 * rows[i].ref_N) << i;
    if (i == 0) continue;
    EXPECT_GT(rows[i].area_mm2, rows[i - 1].area_mm2) << rows[i].ref_N << " N";
    EXPECT_GT(rows[i].sharpness, rows[i - 1].sharpness) << rows[i].ref_N << " N";
  }
  // Hertz: area ~ F^(2/3), so 10x the force gives 10^(2/3) = 4.6x the area (the 8 mm image
  // clips the 10 N patch a little, and the rim's blocks are coarse).
  EXPECT_NEAR(rows[5].area_mm2 / rows[0].area_mm2, std::pow(10.0, 2.0 / 3.0), 0.8);
  const nlohmann::json m = read_json(dir / "metrics.json");
  EXPECT_EQ(m["fingerprint"]["captures"], 6);
  EXPECT_GT(m["fingerprint"]["quality"]["area_vs_force_correlation"].get<double>(), 0.9);
  EXPECT_NE(read_file(dir / "report.html").find("Fingerprint captures (6)"), std::string::npos);
}

TEST(FingerprintProgram, AStopDuringTheRunKeepsTheCapturesMadeBeforeIt) {
  // A capture tool that delivers one image, then fails: the second press stops the run.
  const fs::path tool = fs::temp_directory_path() / "testbed_fp_tool.sh";
  const fs::path count = fs::temp_directory_path() / "testbed_fp_tool.count";
  fs::remove(count);
  std::ofstream(tool) << "#!/bin/sh\n"
                         "# args: --sensor ID --out FILE\n"
                         "[ -e "
                      << count.string()
                      << " ] && exit 1\n"
                         "touch "
                      << count.string()
                      << "\n"
                         "printf 'P5\\n4 2\\n255\\n' > \"$4\"\n"
                         "printf '\\001\\002\\003\\004\\005\\006\\007\\010' >> \"$4\"\n";
  fs::permissions(tool, fs::perms::owner_all);
  const fs::path f = write_scenario(
      "fp_stop",
      fingerprint_scenario("      - move_to: jig\n"
                           "      - repeat: {times: 3, steps: [approach, {press: {until: "
                           "capture}}, release]}\n",
                           "devices:\n  fingerprint: {backend: command, command: {program: " +
                               tool.string() + "}}\n"));
  const fs::path dir = out_dir("fp_stop");
  const RunResult r = run_testbed("run " + f.string() + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("repeat.steps[1].press"), std::string::npos) << r.output;
  const std::vector<CaptureRow> rows = read_captures(dir);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(fs::exists(dir / rows[0].file));
  EXPECT_EQ(read_json(dir / "metrics.json")["outcome"]["status"], "safety_stop");
}

TEST(FingerprintProgram, SameScenarioSameFiles) {
  const std::string args = "run " + scenario("fingerprint_program_3.yaml") + " --out ";
  const fs::path a = out_dir("fp_same_a"), b = out_dir("fp_same_b");
  ASSERT_EQ(run_testbed(args + a.string()).exit_code, 0);
  ASSERT_EQ(run_testbed(args + b.string()).exit_code, 0);
  EXPECT_EQ(read_file(a / "log.csv"), read_file(b / "log.csv"));
  EXPECT_EQ(read_file(a / "captures.csv"), read_file(b / "captures.csv"));
  EXPECT_EQ(read_file(a / "captures/capture_000_jig.png"),
            read_file(b / "captures/capture_000_jig.png"));
}

// The wrist's gravity compensation calibrated in the cell from its own readings, against the
// model's probe (mass and centre of mass below the wrist site, read here from the MJCF) and the
// sensor's bias (the scenario's).
TEST(FingerprintProgram, WristCalibrationRecoversTheProbesMassCentreOfMassAndBias) {
  const fs::path f = write_scenario(
      "fp_calibrate",
      fingerprint_scenario("      - calibrate_wrist\n      - move_to: jig\n      - approach\n"
                           "      - press: {until: capture}\n      - release\n"
                           "    gravity_compensation: true\n",
                           "world:\n  sensors:\n    wrist: {noise_variance_N2: 0.0004, "
                           "delay_samples: 1, bias_N: 0.3}\n"));
  const fs::path dir = out_dir("fp_calibrate");
  const RunResult r = run_testbed("run " + f.string() + " --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json cal = read_json(dir / "metrics.json")["fingerprint"]["wrist_calibration"];
  ASSERT_TRUE(cal.contains("mass_kg")) << cal.dump();
  // The model: holder 0.05 kg with its centre 22 mm below the site, tip 0.01 kg at 65 mm.
  char error[500] = "";
  mjModel* m =
      mj_loadXML((std::string(TESTBED_SOURCE_DIR) + "/models/irb120_fingerprint.xml").c_str(),
                 nullptr, error, sizeof error);
  ASSERT_NE(m, nullptr) << error;
  const int holder = mj_name2id(m, mjOBJ_BODY, "probe_holder");
  const int tip = mj_name2id(m, mjOBJ_BODY, "probe_tip");
  const double mass = m->body_mass[holder] + m->body_mass[tip];
  const double com_z = (m->body_mass[holder] * m->body_ipos[3 * holder + 2] +
                        m->body_mass[tip] * m->body_ipos[3 * tip + 2]) /
                       mass;
  mj_deleteModel(m);
  EXPECT_NEAR(cal["mass_kg"].get<double>(), mass, 0.02 * mass);
  EXPECT_NEAR(cal["centre_of_mass_m"][2].get<double>(), com_z, 0.002);
  EXPECT_NEAR(cal["centre_of_mass_m"][0].get<double>(), 0.0, 0.002);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(cal["bias_force_N"][a].get<double>(), 0.3, 0.02) << a;
  EXPECT_TRUE(cal["gravity_compensation_in_loop"].get<bool>());
  const std::vector<CaptureRow> rows = read_captures(dir);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_NEAR(rows[0].true_N, 5.0, 0.1);
}

}  // namespace
}  // namespace testbed::app_test
