// libFuzzer target: what reaches Robot Web Services from the network, at both ends. The reply
// parsers (JSON, bounded), form bodies, the Digest headers (WWW-Authenticate, Authorization) and
// their check, and the virtual controller's RWS logic on a request cut from the input: each
// must give a value or an RwsError, never a crash, a hang or another exception; the controller
// state must stay one of its values.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "protocols/rws/digest.h"
#include "protocols/rws/rws_codec.h"
#include "virtual/abb/rws_logic.h"

namespace rws = testbed::protocols::rws;
namespace vabb = testbed::virtual_peer::abb;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (auto parse : {+[](std::string_view t) { rws::parse_controller_state(t); },
                     +[](std::string_view t) { rws::parse_execution_state(t); },
                     +[](std::string_view t) { rws::parse_operation_mode(t); },
                     +[](std::string_view t) { rws::parse_rapid_variable(t); },
                     +[](std::string_view t) { rws::parse_form(t); }}) {
    try {
      parse(text);
    } catch (const rws::RwsError&) {
    }
  }
  rws::parse_error_message(text);
  rws::parse_www_authenticate(text);
  if (const auto c = rws::parse_authorization(text)) {
    // What parsed writes back to a header that parses to the same credentials.
    const auto again = rws::parse_authorization(rws::authorization_header(*c));
    if (!again || again->response != c->response || again->uri != c->uri ||
        again->username != c->username) {
      std::abort();
    }
  }
  rws::verify_digest(
      text, "GET", "/rw/panel/ctrlstate?json=1", rws::kRealm,
      [](const std::string& n) { return n.size() % 2 == 0; },
      [](const std::string& u) -> std::optional<std::string> {
        if (u == rws::kDefaultUser) return std::string(rws::kDefaultPassword);
        return std::nullopt;
      });

  // The controller's logic: method | target | authorization | cookie | body, cut at '\n'.
  std::string parts[5];
  std::size_t k = 0;
  for (const char c : text) {
    if (c == '\n' && k < 4) {
      ++k;
    } else {
      parts[k].push_back(c);
    }
  }
  static vabb::RwsLogic logic(rws::kDefaultUser, rws::kDefaultPassword, 3u);
  static vabb::RwsControllerState state = [] {
    vabb::RwsControllerState s;
    s.variables["egm_sample_ms"] = "4";
    return s;
  }();
  vabb::RwsEvent event;
  std::vector<std::string> log;
  const vabb::HttpReply r =
      logic.handle({parts[0], parts[1], parts[2], parts[3], parts[4]}, state, event, log);
  if (r.status < 200 || r.status > 599) std::abort();
  if (!rws::controller_state_from(rws::to_string(state.ctrl))) std::abort();
  return 0;
}
