#pragma once
// The virtual IRC5's Robot Web Services 1.0, without sockets: one HTTP request in (method,
// target, the Authorization and Cookie headers, the body), the reply out, against the
// controller's state. The HTTP server (virtual_abb_controller) calls it under the state's lock.
//
// Authentication as RWS 1.0 does it: a request with neither a session cookie nor valid digest
// credentials gets 401 with a Digest challenge (realm validusers@robapi.abb, qop auth, a fresh
// nonce); valid credentials open a session (Set-Cookie -http-session- and ABBCX) that later
// requests use instead. The calls served, with the controller's rules: the controller state
// (motors on only in AUTO and not in an emergency stop), the operation mode, RAPID execution
// (start needs the motors on; resetpp needs RAPID stopped), the RAPID variables of the project's
// module (numbers only), logout. Anything else: 404.
#include <cstdint>
#include <deque>
#include <map>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "protocols/rws/rws_codec.h"

namespace testbed::virtual_peer::abb {

namespace rws = protocols::rws;

struct RwsControllerState {
  rws::ControllerState ctrl = rws::ControllerState::motoroff;
  rws::OperationMode mode = rws::OperationMode::automatic;
  rws::ExecutionState exec = rws::ExecutionState::stopped;
  std::string task = "T_ROB1";
  std::string module = "TestbedEGM";
  std::map<std::string, std::string> variables;  // by name, in task/module
};

struct HttpRequest {
  std::string method, target, authorization, cookie, body;
};

struct HttpReply {
  int status = 200;
  std::string body;
  std::string content_type = "application/json";
  std::vector<std::pair<std::string, std::string>> headers;
};

enum class RwsEvent {
  none,
  motors_on,
  motors_off,
  rapid_started,
  rapid_stopped,
  pp_reset,
  variable_set
};

class RwsLogic {
 public:
  RwsLogic(std::string user, std::string password, std::uint32_t seed = 1);
  // The reply; `event` says what changed (the controller acts on it), `log` gets a line for
  // what a controller's event log would show (refused logins, refused calls).
  HttpReply handle(const HttpRequest& request, RwsControllerState& state, RwsEvent& event,
                   std::vector<std::string>& log);
  long refused_logins() const { return refused_logins_; }

 private:
  HttpReply challenge();
  std::string new_token(int hex_digits);
  bool nonce_known(const std::string& nonce) const;
  bool session_of(const std::string& cookie_header) const;

  std::string user_, password_;
  std::mt19937_64 random_;
  std::deque<std::string> nonces_;    // issued, newest last (at most 64 kept)
  std::deque<std::string> sessions_;  // open session ids (at most 70, as RWS 1.0)
  long refused_logins_ = 0;
};

}  // namespace testbed::virtual_peer::abb
