#pragma once
// The cell moved to runner/cell.h; the `testbed virtual ...` commands still name it here.
#include "runner/cell.h"

namespace testbed::app {

using runner::Cell;
using runner::make_cell;
using runner::models_dir;
using runner::resolve_model_path;

}  // namespace testbed::app
