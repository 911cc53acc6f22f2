// The task registry: a row for every task.type the schema allows, and rows whose checks use the
// probes they are given (the sim's physics rate, the model's sites) rather than any simulator.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/robots.h"
#include "scenario/json_schema.h"
#include "scenario/loader.h"
#include "scenario/scenario_error.h"
#include "tasks/task_registry.h"

namespace testbed::tasks {
namespace {

std::string scenario(const std::string& name) {
  return std::string(TESTBED_SOURCE_DIR) + "/scenarios/" + name;
}

TEST(TaskRegistry, EveryTaskTypeOfTheSchemaHasItsRow) {
  const nlohmann::json schema = nlohmann::json::parse(scenario::scenario_json_schema());
  const nlohmann::json& types = schema["properties"]["task"]["properties"]["type"]["enum"];
  ASSERT_EQ(types.size(), 6u);
  for (const std::string type : types) {
    const TaskRow* row = find_task(type);
    ASSERT_NE(row, nullptr) << type;
    EXPECT_EQ(std::string(row->name), type);
    EXPECT_NE(row->check, nullptr);
    EXPECT_NE(row->plan, nullptr);
    EXPECT_NE(row->run, nullptr);
  }
  EXPECT_EQ(find_task("draw_circle"), nullptr);
}

TEST(TaskRegistry, TheForceCheckComparesTheSensorRateWithThePhysicsRateItIsGiven) {
  const scenario::LoadedScenario loaded = scenario::load_scenario(
      scenario("irb120_force_step.yaml"), {"world.sensors.plate.sample_rate_hz=600"});
  const TaskRow& row = *find_task("force_control");
  EXPECT_NO_THROW(row.check(loaded, [] { return 1000.0; }));
  try {
    row.check(loaded, [] { return 500.0; });
    FAIL() << "600 Hz sampling passed a 500 Hz physics rate";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key_path(), "world.sensors.plate.sample_rate_hz");
    EXPECT_NE(std::string(e.what()).find("500 Hz"), std::string::npos) << e.what();
  }
}

TEST(TaskRegistry, TheBenchIsCheckedAgainstTheModelSitesItIsGiven) {
  const scenario::LoadedScenario loaded =
      scenario::load_scenario(scenario("fingerprint_program_1.yaml"), {});
  const scenario::BenchSensorConfig& first = loaded.scenario.task.fingerprint.bench.at(0);
  const Eigen::Vector3d p_window(first.window_center_m[0], first.window_center_m[1],
                                 first.window_center_m[2]);
  const kinematics::RobotSpec robot = kinematics::irb120_spec();
  const tool::ToolModel tool = tool::ToolModel::from(loaded.scenario.tool);
  const Eigen::VectorXd home = Eigen::VectorXd::Zero(6);
  const TaskRow& row = *find_task("fingerprint_program");
  const auto plan_with = [&](std::function<std::optional<Eigen::Vector3d>(const std::string&)> f) {
    const TaskSetup setup{loaded, robot, tool, home, std::move(f)};
    return row.plan(setup);
  };
  // 2 mm off the window the scenario gives (1 mm is allowed).
  try {
    // The lambda returns the vector, not Eigen's expression of it (which would refer to a
    // temporary that ends with the lambda).
    plan_with([&](const std::string&) -> std::optional<Eigen::Vector3d> {
      return Eigen::Vector3d(p_window + Eigen::Vector3d(0.002, 0, 0));
    });
    FAIL() << "a bench 2 mm off the model passed";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key_path(), "task.fingerprint.bench[0].window_center_m");
  }
  try {
    plan_with([](const std::string&) { return std::nullopt; });
    FAIL() << "a sensor the model does not have passed";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key_path(), "task.fingerprint.bench[0].name");
    EXPECT_NE(std::string(e.what()).find("fp_" + first.name), std::string::npos) << e.what();
  }
}

TEST(TaskRegistry, RowsSayWhatTheCellMustHaveForThem) {
  const scenario::LoadedScenario loaded =
      scenario::load_scenario(scenario("fingerprint_program_1.yaml"), {});
  std::vector<std::string> bench;
  for (const auto& b : loaded.scenario.task.fingerprint.bench) bench.push_back(b.name);
  ASSERT_FALSE(bench.empty());
  EXPECT_EQ(find_task("fingerprint_program")->fingerprint_sensors(loaded.scenario), bench);
  EXPECT_TRUE(find_task("hold")->fingerprint_sensors(loaded.scenario).empty());
  // Only the drawings need the model's paper where the scenario says it is.
  EXPECT_FALSE(find_task("hold")->draws_on_paper);
  EXPECT_TRUE(find_task("draw_square")->draws_on_paper);
  EXPECT_TRUE(find_task("parallel_lines")->draws_on_paper);
  EXPECT_TRUE(find_task("draw_image")->draws_on_paper);
  EXPECT_FALSE(find_task("force_control")->draws_on_paper);
}

}  // namespace
}  // namespace testbed::tasks
