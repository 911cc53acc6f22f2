#pragma once
// POST /api/run's body, {"scenario": ID, "params": {NAME: VALUE, ...}}, checked against the
// scenario's operator parameters and turned into the `testbed run --set` overrides. Nothing
// from the wire is trusted: the body's size is bounded by the server, every field's type and
// range is checked here, lists are bounded, and the overrides are then loaded and validated by
// the scenario library exactly as the command line would (the child's own checks come last).
#include <string>
#include <variant>
#include <vector>

#include "console/scenario_catalog.h"

namespace testbed::console {

struct StartRequest {
  const ScenarioInfo* scenario = nullptr;
  std::vector<std::string> overrides;  // --set key=value
  int captures_planned = 0;            // fingerprint programs: the progress's denominator
};

struct RequestError {
  int http_status = 400;  // 400 malformed, 404 unknown scenario, 422 a value out of range
  std::string field;      // the body's field at fault
  std::string message;
};

std::variant<StartRequest, RequestError> parse_start_request(
    const std::string& body, const std::vector<ScenarioInfo>& catalog);

}  // namespace testbed::console
