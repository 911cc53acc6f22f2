// Bad input: a clear error naming file, line and key, exit code 2, and no outputs written.
#include <gtest/gtest.h>

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

void expect_bad_input(const std::string& args, const std::string& message, const fs::path& dir) {
  const RunResult r = run_testbed(args + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "a bad run must not leave outputs";
}

TEST(BadInput, UnknownKey) {
  const auto f = write_scenario("unknown_key", "name: x\ncontrol:\n  rate_hz: 125\n  ratehz: 5\n");
  expect_bad_input("run " + f.string(), f.string() + ":4:3: control.ratehz: unknown key 'ratehz'",
                   out_dir("unknown_key"));
}

TEST(BadInput, WrongType) {
  const auto f = write_scenario("wrong_type", "name: x\ntask:\n  square:\n    side_m: big\n");
  expect_bad_input("run " + f.string(),
                   f.string() + ":4:13: task.square.side_m: expected a number, got 'big'",
                   out_dir("wrong_type"));
}

// Only the chosen backend's section is read: one of another backend is bad input naming both
// keys, in validate as in run.
TEST(BadInput, ASectionOfABackendNotChosenNamesBothKeys) {
  const auto f = write_scenario("unchosen_section",
                                "name: x\ndevices:\n  arm:\n    ur: {host: 10.0.0.1}\n"
                                "    backend: sim\n");
  const RunResult v = run_testbed("validate " + f.string());
  EXPECT_EQ(v.exit_code, 2) << v.output;
  EXPECT_NE(v.output.find(f.string() +
                          ":4:9: devices.arm.ur: a section for backend 'ur', but "
                          "devices.arm.backend is 'sim' (" +
                          f.string() + ":5:14)"),
            std::string::npos)
      << v.output;
  expect_bad_input("run " + scenario("demo.yaml") + " --set devices.arm.ur.host=10.0.0.1",
                   "--set devices.arm.ur.host=10.0.0.1: devices.arm.ur: a section for backend "
                   "'ur', but devices.arm.backend is 'sim'",
                   out_dir("unchosen_section"));
}

TEST(BadInput, MissingScenarioFile) {
  const RunResult r = run_testbed("run /nonexistent/scenario.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/scenario.yaml"), std::string::npos) << r.output;
}

TEST(BadInput, BadSetOverride) {
  expect_bad_input("run " + scenario("demo.yaml") + " --set control.rate_hz=fast",
                   "--set control.rate_hz=fast: control.rate_hz: expected a number, got 'fast'",
                   out_dir("bad_set"));
  expect_bad_input("run " + scenario("demo.yaml") + " --set controller.gain=1",
                   "--set controller.gain=1: controller.gain: unknown key", out_dir("bad_set2"));
}

TEST(BadInput, UnknownCameraListsTheModelsCameras) {
  expect_bad_input("run " + scenario("demo.yaml") + " --set outputs.render.cameras=[top]",
                   "the model has no camera 'top' (it has: overview, tool_closeup)",
                   out_dir("bad_camera"));
}

TEST(BadInput, PaperThatIsNotWhereTheModelHasIt) {
  expect_bad_input("run " + scenario("demo.yaml") + " --set paper.center_m=[0.5,0,0.002]",
                   "paper.center_m: [0.5000, 0.0000, 0.0020] m is not where the model's paper is",
                   out_dir("bad_paper"));
}

TEST(BadInput, ControlPeriodNotAWholeNumberOfPhysicsSteps) {
  expect_bad_input("run " + scenario("demo.yaml") + " --set control.rate_hz=300",
                   "is not a whole number of physics steps", out_dir("bad_rate"));
}

TEST(BadInput, SquareOffThePaper) {
  expect_bad_input("run " + scenario("demo.yaml") + " --set task.square.center_on_paper_m=[0.14,0]",
                   "lies off the paper", out_dir("off_paper"));
}

// `--out ""` used to fall back to ./renders/<name>/ and clear the frames and videos an earlier
// run had left there.
TEST(BadInput, AnEmptyOutFolderIsRefusedAndDeletesNothing) {
  const fs::path cwd = out_dir("empty_out_cwd");
  const fs::path kept = cwd / "renders" / "demo" / "frames" / "overview" / "frame_000000.png";
  fs::create_directories(kept.parent_path());
  std::ofstream(kept) << "an earlier run's frame";
  const RunResult r = run_testbed_in(cwd, "run " + scenario("demo.yaml") + " --no-render --out ''");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out: an empty folder name"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(kept));
  EXPECT_FALSE(fs::exists(cwd / "renders" / "demo" / "log.csv"));
  fs::remove_all(cwd);
}

TEST(Cli, ValidateVersionAndHelp) {
  EXPECT_EQ(run_testbed("validate " + scenario("demo.yaml")).exit_code, 0);
  const auto f = write_scenario("validate_bad", "cell: ur10\n");
  const RunResult bad = run_testbed("validate " + f.string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.output.find(":1:7: cell: 'ur10' is not one of"), std::string::npos) << bad.output;
  const RunResult v = run_testbed("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.output.rfind("testbed ", 0), 0u) << v.output;
  EXPECT_EQ(run_testbed("run --help").exit_code, 0);
  EXPECT_EQ(run_testbed("bogus").exit_code, 2);
}

}  // namespace
}  // namespace testbed::app_test
