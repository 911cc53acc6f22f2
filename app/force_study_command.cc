#include "app/force_study_command.h"

#include <fmt/format.h>

#include "app/run_command.h"

namespace testbed::app {

int force_study_command(const ForceStudyRequest& request) {
  study::ForceStudyObserver observer;
  observer.progress = [](const std::string& line) { fmt::print("{}\n", line); };
  observer.error = [](const std::string& line) { fmt::print(stderr, "error: {}\n", line); };
  observer.wrote = [](const std::filesystem::path& f) { fmt::print("{}\n", f.string()); };
  observer.run = run_command;  // each run prints as `testbed run` does
  return study::run_force_study(request, observer);
}

}  // namespace testbed::app
