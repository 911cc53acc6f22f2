#include "app/console_command.h"

#include <signal.h>
#include <unistd.h>

#include "hal/backends/backend_registry.h"

namespace testbed::app {

namespace {

// SIGHUP (the console's terminal closed) is SIGTERM: run_console's signal thread then stops
// the run (its safe stop) and the server, instead of the default end that would leave the
// run to its parent-death signal alone. kill() is async-signal-safe.
extern "C" void hangup_as_term(int) { ::kill(::getpid(), SIGTERM); }

}  // namespace

int console_command(console::ConsoleOptions options) {
  struct sigaction hup {};
  hup.sa_handler = hangup_as_term;
  sigemptyset(&hup.sa_mask);
  hup.sa_flags = SA_RESTART;
  ::sigaction(SIGHUP, &hup, nullptr);
  // The registry describes each backend, so a backend added there shows on the page as is.
  options.describe_backend = [](const std::string& name) -> nlohmann::json {
    const hal::backends::Backend* b = hal::backends::find_backend(name);
    if (!b) return {{"known", false}};
    return {{"known", true}, {"summary", b->summary}, {"simulated", b->simulated_world}};
  };
  return console::run_console(std::move(options));
}

}  // namespace testbed::app
