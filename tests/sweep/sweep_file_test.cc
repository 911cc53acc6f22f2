// The sweep file is read as strictly as a scenario: every mistake names the file, the line and
// the key.
#include "sweep/sweep_file.h"

#include <gtest/gtest.h>

#include "scenario/scenario_error.h"
#include "tests/sweep/sweep_test_helpers.h"

namespace testbed::sweep_test {
namespace {

namespace fs = std::filesystem;

// The error's text for `yaml` as a sweep file in `dir` (its base resolved from there).
std::string error_of(const fs::path& dir, const std::string& yaml) {
  const fs::path file = write_file(dir / "bad.yaml", yaml);
  try {
    sweep::parse_sweep_file(file);
  } catch (const scenario::ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

class SweepFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::copy_file(shipped_scenario("irb120_force_step.yaml"), dir_ / "base.yaml");
  }
  fs::path dir_;
};

TEST_F(SweepFileTest, ReadsGridRandomFiguresAndPathsRelativeToTheFile) {
  const fs::path file = write_file(dir_ / "ok.yaml",
                                   "base: base.yaml\n"
                                   "set: {task.force.control_s: 1.5}\n"
                                   "grid:\n"
                                   "  force_controller.type: [pid, lqg]\n"
                                   "  world.tool.stiffness_N_m: {from: 500, to: 8000, count: 3, "
                                   "scale: log}\n"
                                   "  seed: {from: 1, to: 3}\n"
                                   "random:\n"
                                   "  count: 2\n"
                                   "  seed: 9\n"
                                   "  keys:\n"
                                   "    force_controller.pid.p: {uniform: [0.01, 0.02]}\n"
                                   "figures: {settling_2_s: force_control.step.settling_time_2_s}\n"
                                   "out: results\n");
  const sweep::SweepFile s = sweep::parse_sweep_file(file);
  EXPECT_EQ(s.name, "ok");
  EXPECT_EQ(s.base, dir_ / "base.yaml");
  EXPECT_EQ(s.out_dir, dir_ / "results");
  ASSERT_EQ(s.fixed.size(), 1u);
  EXPECT_EQ(s.fixed[0], "task.force.control_s=1.5");
  ASSERT_EQ(s.grid.size(), 3u);
  EXPECT_EQ(s.grid[0].values, (std::vector<std::string>{"pid", "lqg"}));
  // 500 * 4^k: a log range's ends exactly, the middle at the geometric mean.
  EXPECT_EQ(s.grid[1].values, (std::vector<std::string>{"500", "2000", "8000"}));
  EXPECT_EQ(s.grid[2].values, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(s.random.count, 2);
  EXPECT_EQ(s.random.seed, 9u);
  EXPECT_EQ(s.swept_keys(),
            (std::vector<std::string>{"force_controller.type", "world.tool.stiffness_N_m", "seed",
                                      "force_controller.pid.p"}));
  EXPECT_EQ(s.where("seed"), (dir_ / "ok.yaml").string() + ":6:3");
}

TEST_F(SweepFileTest, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of(dir_,
                                 "base: base.yaml\n"
                                 "grid: {seed: [1, 2]}\n"
                                 "figures: {f: run.sim_time_s}\n"
                                 "jobs: 4\n");
  EXPECT_NE(e.find("bad.yaml:4:1: jobs: unknown key"), std::string::npos) << e;
}

TEST_F(SweepFileTest, WrongTypesNameFileLineAndKey) {
  EXPECT_NE(error_of(dir_,
                     "base: base.yaml\n"
                     "grid:\n"
                     "  seed: {from: one, to: 3}\n"
                     "figures: {f: run.sim_time_s}\n")
                .find("bad.yaml:3:16: grid.seed.from: expected a number, got 'one'"),
            std::string::npos);
  EXPECT_NE(error_of(dir_,
                     "base: base.yaml\n"
                     "grid:\n"
                     "  seed: 3\n"
                     "figures: {f: run.sim_time_s}\n")
                .find("bad.yaml:3:9: grid.seed: expected a list of values or a range"),
            std::string::npos);
  EXPECT_NE(error_of(dir_,
                     "base: base.yaml\n"
                     "random: {count: 2, keys: {seed: {normal: [0, 1]}}}\n"
                     "figures: {f: run.sim_time_s}\n")
                .find("random.keys.seed.normal: unknown key"),
            std::string::npos);
}

TEST_F(SweepFileTest, MissingBaseScenarioNamesItsLine) {
  const std::string e = error_of(dir_,
                                 "name: x\n"
                                 "base: nowhere.yaml\n"
                                 "grid: {seed: [1]}\n"
                                 "figures: {f: run.sim_time_s}\n");
  EXPECT_NE(e.find("bad.yaml:2:7: base: no scenario file at"), std::string::npos) << e;
  EXPECT_NE(error_of(dir_, "grid: {seed: [1]}\nfigures: {f: a}\n").find("base: missing"),
            std::string::npos);
}

TEST_F(SweepFileTest, NothingToSweepAndNoFiguresAreErrors) {
  EXPECT_NE(error_of(dir_, "base: base.yaml\nfigures: {f: a}\n").find("nothing to sweep"),
            std::string::npos);
  EXPECT_NE(error_of(dir_, "base: base.yaml\ngrid: {seed: [1]}\n").find("figures: missing"),
            std::string::npos);
}

TEST_F(SweepFileTest, TooManyRunsIsAnErrorNotAnOutOfMemoryAbort) {
  const std::string e = error_of(dir_,
                                 "base: base.yaml\n"
                                 "grid:\n"
                                 "  a.x: {from: 0, to: 1, count: 1000}\n"
                                 "  a.y: {from: 0, to: 1, count: 1000}\n"
                                 "  a.z: {from: 0, to: 1, count: 1000}\n"
                                 "figures: {f: run.sim_time_s}\n");
  EXPECT_NE(e.find("bad.yaml:3:3: grid: 1000000000 runs; at most 1000000 in one sweep"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace testbed::sweep_test
