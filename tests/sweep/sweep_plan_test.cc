// The plan: grid points in a fixed order (first key slowest) times random samples that are the
// same on every machine and every call.
#include "sweep/sweep_plan.h"

#include <gtest/gtest.h>

#include <set>

#include "tests/sweep/sweep_test_helpers.h"

namespace testbed::sweep_test {
namespace {

namespace fs = std::filesystem;

sweep::SweepFile grid_and_random(uint64_t seed) {
  sweep::SweepFile s;
  s.fixed = {"task.force.control_s=1"};
  s.grid = {{"force_controller.type", {"pid", "lqg"}}, {"seed", {"1", "2", "3"}}};
  s.random.count = 4;
  s.random.seed = seed;
  sweep::RandomKey p{"force_controller.pid.p", sweep::RandomKey::Kind::kLogUniform, 0.001, 0.1, {}};
  sweep::RandomKey n{"n", sweep::RandomKey::Kind::kInteger, 3, 5, {}};
  sweep::RandomKey c{"c", sweep::RandomKey::Kind::kChoice, 0, 0, {"a", "b"}};
  s.random.keys = {p, n, c};
  return s;
}

TEST(SweepPlan, GridTimesSamplesFirstKeySlowest) {
  const sweep::SweepFile s = grid_and_random(7);
  const std::vector<sweep::SweepRun> runs = sweep::expand_plan(s);
  ASSERT_EQ(runs.size(), 2u * 3u * 4u);
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].index, static_cast<int>(i));
  EXPECT_EQ(runs[0].values[0].second, "pid");
  EXPECT_EQ(runs[0].values[1].second, "1");
  EXPECT_EQ(runs[4].values[1].second, "2");     // after the 4 samples of seed 1
  EXPECT_EQ(runs[12].values[0].second, "lqg");  // after 3 seeds x 4 samples
  // Sample s is the same at every grid point (common random numbers across the grid).
  EXPECT_EQ(runs[1].values[2], runs[13].values[2]);
  EXPECT_EQ(runs[1].overrides(s).front(), "task.force.control_s=1");
  EXPECT_EQ(runs[1].overrides(s).size(), 1u + 5u);
}

TEST(SweepPlan, RandomSamplesAreReproducibleInRangeAndDependOnTheSeed) {
  const auto a = sweep::expand_plan(grid_and_random(7));
  const auto b = sweep::expand_plan(grid_and_random(7));
  const auto c = sweep::expand_plan(grid_and_random(8));
  std::set<std::string> ints, choices, gains;
  bool differs = false;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].values, b[i].values);
    differs = differs || a[i].values != c[i].values;
    const double p = std::stod(a[i].values[2].second);
    EXPECT_GE(p, 0.001);
    EXPECT_LT(p, 0.1);
    gains.insert(a[i].values[2].second);
    ints.insert(a[i].values[3].second);
    choices.insert(a[i].values[4].second);
  }
  EXPECT_TRUE(differs);
  EXPECT_EQ(gains.size(), 4u);  // 4 distinct samples
  for (const std::string& n : ints) EXPECT_TRUE(n == "3" || n == "4" || n == "5") << n;
  for (const std::string& x : choices) EXPECT_TRUE(x == "a" || x == "b") << x;
}

TEST(SweepPlan, TheShippedStiffnessSweepIs200Runs) {
  const sweep::SweepFile s = sweep::parse_sweep_file(std::string(TESTBED_SOURCE_DIR) +
                                                     "/scenarios/sweeps/force_stiffness.yaml");
  const auto runs = sweep::expand_plan(s);
  ASSERT_EQ(runs.size(), 200u);
  EXPECT_EQ(runs.front().label(), "force_controller.type=pid world.tool.stiffness_N_m=550 seed=1");
  EXPECT_EQ(runs.back().label(), "force_controller.type=mpc world.tool.stiffness_N_m=9000 seed=5");
}

}  // namespace
}  // namespace testbed::sweep_test
