#include "app/console_command.h"

#include "hal/backends/backend_registry.h"

namespace testbed::app {

int console_command(console::ConsoleOptions options) {
  // The registry describes each backend, so a backend added there shows on the page as is.
  options.describe_backend = [](const std::string& name) -> nlohmann::json {
    const hal::backends::Backend* b = hal::backends::find_backend(name);
    if (!b) return {{"known", false}};
    return {{"known", true}, {"summary", b->summary}, {"simulated", b->simulated_world}};
  };
  return console::run_console(std::move(options));
}

}  // namespace testbed::app
