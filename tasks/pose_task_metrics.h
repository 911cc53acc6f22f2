#pragma once
// metrics.json's sections of the tasks on a motion plan (hold, draw_square, parallel_lines,
// draw_image): the tracking of the tool paths, the tool force, the ink, and each drawing's
// measure against its target (mm, degrees: the unit in each key).
#include <nlohmann/json.hpp>

#include "tasks/ink_metrics.h"
#include "tasks/line_metrics.h"
#include "tasks/motion_plan.h"
#include "tasks/task_runner.h"

namespace testbed::tasks {

nlohmann::json tracking_json(const RunMetrics& run);
nlohmann::json force_json(const RunMetrics& run);
nlohmann::json ink_json(const InkMetrics& ink);

// draw_square: the square measured on the tip's centre line (the ink samples).
nlohmann::json square_json(double commanded_side_m, const InkMetrics& ink);

// The lines task measured from the ink (mm, degrees), with the seed's targets beside them.
nlohmann::json lines_json(const TwoLinesMetrics& m, const LinesTarget& target);

}  // namespace testbed::tasks
