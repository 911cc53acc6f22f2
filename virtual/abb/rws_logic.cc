#include "virtual/abb/rws_logic.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "protocols/rws/digest.h"

namespace testbed::virtual_peer::abb {

namespace {

constexpr std::size_t kMaxNonces = 64;
constexpr std::size_t kMaxSessions = 70;
constexpr char kSessionCookie[] = "-http-session-";

// RWS 1.0's error codes for the refusals served here (the values RobotWare reports).
constexpr long kNotAllowed = -1073445865;   // "Operation not allowed in current state"
constexpr long kNotFound = -1073442817;     // "Resource not found"
constexpr long kBadArgument = -1073445859;  // "Invalid argument"

HttpReply json_reply(int status, std::string body) {
  return {status, std::move(body), "application/json", {}};
}
HttpReply no_content() { return {204, {}, "text/plain", {}}; }
HttpReply refused(int status, long code, const std::string& message) {
  return json_reply(status, rws::error_reply(code, message));
}

std::string query_value(const std::string& query, const std::string& key) {
  try {
    const rws::Form f = rws::parse_form(query);
    return rws::form_value(f, key).value_or("");
  } catch (const rws::RwsError&) {
    return {};
  }
}

bool is_number(const std::string& s) {
  double v = 0.0;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && p == s.data() + s.size() && std::isfinite(v);
}

}  // namespace

RwsLogic::RwsLogic(std::string user, std::string password, std::uint32_t seed)
    : user_(std::move(user)), password_(std::move(password)), random_(seed) {}

std::string RwsLogic::new_token(int hex_digits) {
  std::string t;
  while (static_cast<int>(t.size()) < hex_digits) t += fmt::format("{:016x}", random_());
  return t.substr(0, static_cast<std::size_t>(hex_digits));
}

bool RwsLogic::nonce_known(const std::string& nonce) const {
  return std::find(nonces_.begin(), nonces_.end(), nonce) != nonces_.end();
}

bool RwsLogic::session_of(const std::string& cookie_header) const {
  if (cookie_header.empty() || cookie_header.size() > 1024) return false;
  std::size_t start = 0;
  while (start < cookie_header.size()) {
    std::size_t end = cookie_header.find(';', start);
    if (end == std::string::npos) end = cookie_header.size();
    std::string pair = cookie_header.substr(start, end - start);
    pair.erase(0, pair.find_first_not_of(' '));
    const std::size_t eq = pair.find('=');
    if (eq != std::string::npos && pair.substr(0, eq) == kSessionCookie) {
      const std::string id = pair.substr(eq + 1);
      return std::find(sessions_.begin(), sessions_.end(), id) != sessions_.end();
    }
    start = end + 1;
  }
  return false;
}

HttpReply RwsLogic::challenge() {
  const std::string nonce = new_token(32);
  nonces_.push_back(nonce);
  while (nonces_.size() > kMaxNonces) nonces_.pop_front();
  HttpReply r = json_reply(401, rws::error_reply(401, "Unauthorized"));
  r.headers.emplace_back(
      "WWW-Authenticate",
      rws::www_authenticate_header({rws::kRealm, nonce, new_token(16), "auth", "MD5"}));
  return r;
}

HttpReply RwsLogic::handle(const HttpRequest& request, RwsControllerState& state, RwsEvent& event,
                           std::vector<std::string>& log) {
  event = RwsEvent::none;
  // Authentication: a session, or digest credentials that open one.
  if (!session_of(request.cookie)) {
    if (request.authorization.empty()) return challenge();
    const rws::DigestVerdict verdict = rws::verify_digest(
        request.authorization, request.method, request.target, rws::kRealm,
        [this](const std::string& n) { return nonce_known(n); },
        [this](const std::string& u) -> std::optional<std::string> {
          if (u == user_) return password_;
          return std::nullopt;
        });
    if (verdict != rws::DigestVerdict::ok) {
      ++refused_logins_;
      const auto c = rws::parse_authorization(request.authorization);
      log.push_back(fmt::format("RWS: login refused for user '{}': {}",
                                c ? c->username.substr(0, 40) : std::string("?"),
                                rws::to_string(verdict)));
      return challenge();
    }
    const std::string id = new_token(24);
    sessions_.push_back(id);
    while (sessions_.size() > kMaxSessions) sessions_.pop_front();
    HttpReply r = handle(
        {request.method, request.target, {}, std::string(kSessionCookie) + "=" + id, request.body},
        state, event, log);
    r.headers.emplace_back("Set-Cookie",
                           fmt::format("{}={}; path=/; httponly", kSessionCookie, id));
    r.headers.emplace_back("Set-Cookie",
                           fmt::format("ABBCX={}; path=/; httponly", sessions_.size()));
    return r;
  }

  const auto [path, query] = rws::split_target(request.target);
  const std::string action = query_value(query, "action");
  rws::Form form;
  try {
    form = rws::parse_form(request.body);
  } catch (const rws::RwsError& e) {
    return refused(400, kBadArgument, e.what());
  }
  const bool get = request.method == "GET", post = request.method == "POST";

  if (path == "/logout" && get) {
    const std::string cookie = request.cookie;
    std::erase_if(sessions_, [&](const std::string& id) {
      return cookie.find(std::string(kSessionCookie) + "=" + id) != std::string::npos;
    });
    return json_reply(200, "{}");
  }
  if (path == "/rw/panel/ctrlstate") {
    if (get) return json_reply(200, rws::controller_state_reply(state.ctrl));
    if (post && action == "setctrlstate") {
      const std::string want = rws::form_value(form, "ctrl-state").value_or("");
      if (want != "motoron" && want != "motoroff") {
        return refused(400, kBadArgument, fmt::format("ctrl-state '{}'", want.substr(0, 40)));
      }
      if (want == "motoron") {
        if (state.mode != rws::OperationMode::automatic) {
          return refused(403, kNotAllowed, "Motors on through RWS needs AUTO mode");
        }
        if (state.ctrl != rws::ControllerState::motoroff &&
            state.ctrl != rws::ControllerState::motoron) {
          return refused(
              403, kNotAllowed,
              fmt::format("Operation not allowed in state {}", rws::to_string(state.ctrl)));
        }
        state.ctrl = rws::ControllerState::motoron;
        event = RwsEvent::motors_on;
      } else {
        state.ctrl = rws::ControllerState::motoroff;
        event = RwsEvent::motors_off;
      }
      return no_content();
    }
  }
  if (path == "/rw/panel/opmode" && get) {
    return json_reply(200, rws::operation_mode_reply(state.mode));
  }
  if (path == "/rw/rapid/execution") {
    if (get) return json_reply(200, rws::execution_state_reply(state.exec));
    if (post && action == "start") {
      for (const char* key : {"regain", "execmode", "cycle", "condition", "stopatbp"}) {
        if (!rws::form_value(form, key)) {
          return refused(400, kBadArgument, fmt::format("start: '{}' missing", key));
        }
      }
      if (state.ctrl != rws::ControllerState::motoron) {
        return refused(403, kNotAllowed, "Operation not allowed: the motors are off");
      }
      if (state.exec == rws::ExecutionState::running) {
        return refused(403, kNotAllowed, "RAPID is already running");
      }
      state.exec = rws::ExecutionState::running;
      event = RwsEvent::rapid_started;
      return no_content();
    }
    if (post && action == "stop") {
      if (state.exec == rws::ExecutionState::running) event = RwsEvent::rapid_stopped;
      state.exec = rws::ExecutionState::stopped;
      return no_content();
    }
    if (post && action == "resetpp") {
      if (state.exec == rws::ExecutionState::running) {
        return refused(403, kNotAllowed, "resetpp: RAPID is running");
      }
      event = RwsEvent::pp_reset;
      return no_content();
    }
  }
  constexpr std::string_view symbols = "/rw/rapid/symbol/data/RAPID/";
  if (path.rfind(symbols, 0) == 0) {
    const std::string rest = path.substr(symbols.size());
    const std::string prefix = state.task + "/" + state.module + "/";
    const auto it = rest.rfind(prefix, 0) == 0 ? state.variables.find(rest.substr(prefix.size()))
                                               : state.variables.end();
    if (it == state.variables.end()) {
      return refused(400, kNotFound, fmt::format("Symbol RAPID/{} not found", rest.substr(0, 80)));
    }
    if (get) {
      return json_reply(200,
                        rws::rapid_variable_reply(state.task, state.module, it->first, it->second));
    }
    if (post && action == "set") {
      const std::string value = rws::form_value(form, "value").value_or("");
      if (!is_number(value)) {
        return refused(400, kBadArgument,
                       fmt::format("value '{}' is not a num", value.substr(0, 40)));
      }
      it->second = value;
      event = RwsEvent::variable_set;
      return no_content();
    }
  }
  return refused(404, kNotFound,
                 fmt::format("{} {} not served", request.method, path.substr(0, 80)));
}

}  // namespace testbed::virtual_peer::abb
