#include "controllers/pose_tracker.h"

namespace testbed::controllers {

const char* to_string(TrackerStatus s) {
  switch (s) {
    case TrackerStatus::ok:
      return "ok";
    case TrackerStatus::singular:
      return "singular";
    case TrackerStatus::no_solution:
      return "no_solution";
  }
  return "?";
}

}  // namespace testbed::controllers
