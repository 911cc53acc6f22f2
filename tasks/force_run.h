#pragma once
// force_control (seed 2's probing task) as a row of the task registry: its settings checked
// against each other and the force limit, the run (on the cell's rig, or the thesis's linear
// model with no robot), and the metrics.json "force_control" section (step response, RLS
// estimates against the sim's true contact).
#include "tasks/task_registry.h"

namespace testbed::tasks {

extern const TaskRow kForceControlTask;

}  // namespace testbed::tasks
