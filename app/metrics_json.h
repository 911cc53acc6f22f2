#pragma once
// metrics.json: the numbers a run is judged by, in SI units with the unit in each key.
#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "tasks/ink_metrics.h"
#include "tasks/line_metrics.h"
#include "tasks/motion_plan.h"
#include "tasks/task_runner.h"

namespace testbed::app {

nlohmann::json make_metrics_json(const scenario::Scenario& s, const tasks::RunOutcome& outcome,
                                 const tasks::RunMetrics& run, const tasks::InkMetrics& ink,
                                 double wall_time_s);

// The control loop's own figures (metrics.json run.*): missed and late cycles, the measured
// cycle period and compute time, the log writer's queue.
void add_loop_json(nlohmann::json& metrics, const tasks::LoopStats& loop);

// The lines task measured from the ink (mm, degrees), with the seed's targets beside them.
nlohmann::json make_lines_json(const tasks::TwoLinesMetrics& m, const tasks::LinesTarget& target);

}  // namespace testbed::app
