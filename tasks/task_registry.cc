#include "tasks/task_registry.h"

#include "tasks/fingerprint_run.h"
#include "tasks/force_run.h"
#include "tasks/pose_tasks.h"

namespace testbed::tasks {

namespace {

// One row per task.type; a new task is a row here and its file.
const TaskRow* const kTasks[] = {&kHoldTask,      &kDrawSquareTask,   &kParallelLinesTask,
                                 &kDrawImageTask, &kForceControlTask, &kFingerprintProgramTask};

}  // namespace

const TaskRow* find_task(const std::string& type) {
  for (const TaskRow* row : kTasks) {
    if (type == row->name) return row;
  }
  return nullptr;
}

}  // namespace testbed::tasks
