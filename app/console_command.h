#pragma once
// `testbed console`: the operator's web page (console/ does the work; this is its wiring).
#include "console/console_server.h"

namespace testbed::app {

int console_command(console::ConsoleOptions options);

}  // namespace testbed::app
