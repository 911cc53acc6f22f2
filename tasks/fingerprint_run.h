#pragma once
// fingerprint_program (the fingerprint test programs) as a row of the task registry: the
// checks against the cell before anything moves (and, in sim, the bench against the model), the
// run on the rig, and its outputs: every capture as captures/capture_NNN_<sensor>.png with a
// row in captures.csv (sensor, time, force at capture, pose, image quality), and the
// metrics.json "fingerprint" section (the KPIs).
#include "tasks/task_registry.h"

namespace testbed::tasks {

extern const TaskRow kFingerprintProgramTask;

}  // namespace testbed::tasks
