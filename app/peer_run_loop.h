#pragma once
// How the `testbed virtual ...` commands run once their peer serves: until Ctrl-C (SIGINT),
// SIGTERM or a duration (app/stop_on_signal.h).
#include "app/stop_on_signal.h"

namespace testbed::app {

// Returns once SIGINT or SIGTERM came or `duration_s` passed (0: no limit), looking every
// 20 ms; the peer runs on its own threads meanwhile.
void run_until_stopped(double duration_s);

}  // namespace testbed::app
