// `testbed sweep plan` and `testbed sweep submit --slurm --dry-run` as a user runs them, on a
// 2 x 3 sweep of the force step: the plan lists the 6 runs in the file's order, and the batch
// script the dry run prints is one array task per unfinished run, each running that run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

#include "tests/sweep/sweep_test_helpers.h"

namespace testbed::sweep_test {
namespace {

namespace fs = std::filesystem;

struct ShellResult {
  int code = -1;
  std::string output;  // stdout and stderr
};

// A shell command line in `dir`, stdout and stderr together, at most 120 s (coreutils timeout:
// exit 124 past that).
ShellResult shell_in(const fs::path& dir, const std::string& command_line) {
  const std::string cmd = "cd '" + dir.string() + "' && timeout 120 " + command_line + " 2>&1";
  ShellResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) r.output.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The sweep's two keys: the controller (slowest) and the probe's stiffness, 1000 to 4000 N/m
// log-spaced in 3 values: 1000, 2000, 4000 (each twice the last).
const std::vector<std::string> kControllers = {"pid", "lqg"};
const std::vector<double> kStiffness_N_m = {1000, 2000, 4000};

fs::path write_six_run_sweep(const fs::path& dir) {
  return write_file(dir / "six.yaml", "base: " + shipped_scenario("irb120_force_step.yaml") +
                                          "\n"
                                          "set:\n"
                                          "  task.force.control_s: 1.0\n"
                                          "grid:\n"
                                          "  force_controller.type: [pid, lqg]\n"
                                          "  world.tool.stiffness_N_m: {from: 1000, to: 4000, "
                                          "count: 3, scale: log}\n"
                                          "figures:\n"
                                          "  settling_2_s: force_control.step.settling_time_2_s\n"
                                          "out: out\n");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    // The validation's progress on stderr, printed only when it takes over a second.
    if (!line.starts_with("validating: ")) lines.push_back(line);
  }
  return lines;
}

TEST(SweepCommands, PlanListsEveryRunWithItsOverridesInTheFilesOrder) {
  const fs::path dir = fresh_dir("plan_six");
  write_six_run_sweep(dir);
  const ShellResult r = shell_in(dir, std::string(TESTBED_BINARY) + " sweep plan six.yaml");
  ASSERT_EQ(r.code, 0) << r.output;

  const std::vector<std::string> lines = lines_of(r.output);
  ASSERT_EQ(lines.size(), 1u + 1u + 6u + 1u) << r.output;
  // Paths as the command makes them absolute: from the working folder (getcwd: no symlinks).
  EXPECT_EQ(lines[0],
            "six.yaml: base " +
                fs::path(shipped_scenario("irb120_force_step.yaml")).lexically_normal().string() +
                ", 6 runs into " + (fs::canonical(dir) / "out").string());
  EXPECT_EQ(lines[1], "every run: task.force.control_s=1.0");
  // The first key varies slowest; the log range's values are 1000 * 2^k.
  int index = 0;
  for (const std::string& controller : kControllers) {
    for (const double k : kStiffness_N_m) {
      char expected[160];
      std::snprintf(expected, sizeof expected,
                    "%04d  force_controller.type=%s world.tool.stiffness_N_m=%.0f", index,
                    controller.c_str(), k);
      EXPECT_EQ(lines[static_cast<size_t>(2 + index)], expected);
      ++index;
    }
  }
  EXPECT_EQ(lines.back(), "6 runs, every scenario valid");
  // A plan starts nothing and writes nothing.
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

TEST(SweepCommands, SubmitDryRunPrintsAnArrayJobWhoseTasksRunTheirRun) {
  const fs::path dir = fresh_dir("submit_six");
  const fs::path file = write_six_run_sweep(dir);
  // An sbatch that records being called: a dry run must not call it.
  fs::create_directories(dir / "bin");
  write_file(dir / "bin" / "sbatch", "#!/bin/sh\ntouch '" + (dir / "sbatch_called").string() +
                                         "'\necho 'sbatch: not here' >&2\nexit 1\n");
  fs::permissions(dir / "bin" / "sbatch", fs::perms::owner_all);
  const std::string env = "env PATH='" + (dir / "bin").string() + "':\"$PATH\" ";
  const std::string submit = env + TESTBED_BINARY + " sweep submit six.yaml --slurm --dry-run";

  const ShellResult r = shell_in(dir, submit + " --partition short --time 5:00 --max-parallel 2");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string& s = r.output;
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u) << s;
  EXPECT_NE(s.find("#SBATCH --job-name=testbed-six\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --array=0-5%2\n"), std::string::npos) << s;  // 6 runs, 2 at once
  EXPECT_NE(s.find("#SBATCH --partition=short\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --time=5:00\n"), std::string::npos) << s;
  const std::string out = (fs::canonical(dir) / "out").string();
  EXPECT_NE(s.find("#SBATCH --output=" + out + "/slurm/task_%A_%a.out\n"), std::string::npos) << s;
  EXPECT_NE(s.find("exec '" + fs::canonical(TESTBED_BINARY).string() + "' sweep run-one '" +
                   (fs::canonical(dir) / file.filename()).string() + "' --out '" + out +
                   "' --index \"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos)
      << s;
  // Nothing submitted, nothing written.
  EXPECT_FALSE(fs::exists(dir / "sbatch_called"));
  EXPECT_FALSE(fs::exists(dir / "out"));

  // The script as a Slurm node runs it, for array task 5: run 0005 (lqg, 4000 N/m) finishes in
  // the sweep's run folder.
  write_file(dir / "six.sbatch", s);
  const ShellResult task = shell_in(dir, "env SLURM_ARRAY_TASK_ID=5 bash six.sbatch");
  ASSERT_EQ(task.code, 0) << task.output;
  const fs::path run = dir / "out" / "runs" / "0005";
  EXPECT_TRUE(fs::exists(run / "sweep_finished.json")) << task.output;
  const nlohmann::json metrics = nlohmann::json::parse(read_text(run / "metrics.json"));
  EXPECT_EQ(metrics["force_control"]["controller"], "lqg");
  // The contact is the 4000 N/m probe in series with the plate: under 4000 N/m, over what the
  // nominal 2000 N/m probe alone could give.
  const double contact_N_m = metrics["force_control"]["true_stiffness_N_m"].get<double>();
  EXPECT_GT(contact_N_m, 2000.0);
  EXPECT_LE(contact_N_m, 4000.0);
  EXPECT_FALSE(fs::exists(dir / "out" / "runs" / "0004"));

  // Submitted again, the finished run is left out of the array.
  const ShellResult again = shell_in(dir, submit);
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("#SBATCH --array=0-4\n"), std::string::npos) << again.output;
  EXPECT_EQ(again.output.find("--partition"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "sbatch_called"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::sweep_test
