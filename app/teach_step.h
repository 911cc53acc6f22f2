#pragma once
// On hardware with teach_in_freedrive: runs the teach-point protocol on the rig (the user moves
// the arm and presses Enter twice), then plans the lines from the taught configurations with a
// lift first. Returns an exit code when it fails (the rig is stopped), nothing when the plan in
// `run` is ready.
#include <optional>

#include "app/prepared_run.h"

namespace testbed::app {

std::optional<int> teach_and_replan(PreparedRun& run);

}  // namespace testbed::app
