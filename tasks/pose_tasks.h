#pragma once
// The tasks that run a motion plan (joint moves, tool paths, holds) on the one control loop
// (tasks/task_runner.h): hold, draw_square, parallel_lines, draw_image. Their rows of the task
// registry.
#include "tasks/task_registry.h"

namespace testbed::tasks {

extern const TaskRow kHoldTask;
extern const TaskRow kDrawSquareTask;
extern const TaskRow kParallelLinesTask;
extern const TaskRow kDrawImageTask;

}  // namespace testbed::tasks
