#include "controllers/force/force_types.h"

namespace testbed::controllers::force {

const char* to_string(ControlStatus status) {
  switch (status) {
    case ControlStatus::kOk:
      return "ok";
    case ControlStatus::kSaturated:
      return "saturated";
    case ControlStatus::kInvalidInput:
      return "invalid_input";
    case ControlStatus::kNotConverged:
      return "not_converged";
  }
  return "unknown";
}

}  // namespace testbed::controllers::force
