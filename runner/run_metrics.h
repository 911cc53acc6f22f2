#pragma once
// metrics.json: the numbers a run is judged by, in SI units with the unit in each key. Here the
// sections every run has (what ran, its outcome, its cycles and phases, the loop's timing); the
// task's own sections come from its row (tasks/task_registry.h).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "tasks/control_loop.h"
#include "tasks/task_runner.h"

namespace testbed::runner {

nlohmann::json make_metrics_json(const scenario::Scenario& s, const tasks::RunOutcome& outcome,
                                 const tasks::RunMetrics& run, double wall_time_s);

// The control loop's own figures (metrics.json run.*): missed and late cycles, the measured
// cycle period and compute time, the log writer's queue. Returns what the user should be told
// (dropped log rows, stalls), one line each.
std::vector<std::string> add_loop_json(nlohmann::json& metrics, const tasks::LoopStats& loop);

}  // namespace testbed::runner
