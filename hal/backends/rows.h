#pragma once
// The registry's rows, one function per backend (its file: hal/backends/<backend>_row.cc):
// each adapts its backend folder's devices to the row's check and factories.
#include "hal/backends/backend_registry.h"

namespace testbed::hal::backends {

Backend sim_row();
Backend mock_row();
Backend mock_rt_row();
Backend ur_row();
Backend abb_row();
Backend command_row();
Backend serial_row();
Backend replay_row();

}  // namespace testbed::hal::backends
