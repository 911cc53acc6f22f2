#include "protocols/rws/rws_codec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

namespace testbed::protocols::rws {

namespace {

using nlohmann::json;

constexpr int kMaxJsonDepth = 16;

// The reply as JSON: bounded in size and nesting (the SAX callback sees each level).
json parse_json(std::string_view body, const char* what) {
  if (body.size() > kMaxReplyBytes) {
    throw RwsError(fmt::format("{}: reply of {} bytes, more than the {} allowed", what, body.size(),
                               kMaxReplyBytes));
  }
  int depth = 0;
  bool too_deep = false;
  json::parser_callback_t limit = [&](int d, json::parse_event_t event, json&) {
    if (event == json::parse_event_t::object_start || event == json::parse_event_t::array_start) {
      depth = std::max(depth, d + 1);
      if (d + 1 > kMaxJsonDepth) too_deep = true;
    }
    return !too_deep;
  };
  json j = json::parse(body.begin(), body.end(), limit, false);
  if (too_deep) throw RwsError(fmt::format("{}: reply nested deeper than {}", what, kMaxJsonDepth));
  if (j.is_discarded()) throw RwsError(fmt::format("{}: the reply is not JSON", what));
  return j;
}

// The first state object of an RWS reply: _embedded._state[0] (1.0) or state[0] (2.0).
const json& first_state(const json& j, const char* what) {
  const json* list = nullptr;
  if (j.is_object()) {
    if (const auto e = j.find("_embedded"); e != j.end() && e->is_object()) {
      if (const auto s = e->find("_state"); s != e->end()) list = &*s;
    }
    if (!list) {
      if (const auto s = j.find("state"); s != j.end()) list = &*s;
    }
  }
  if (!list || !list->is_array() || list->empty() || !(*list)[0].is_object()) {
    throw RwsError(fmt::format("{}: the reply has no state (_embedded._state)", what));
  }
  return (*list)[0];
}

std::string string_field(const json& state, const char* field, const char* what) {
  const auto it = state.find(field);
  if (it == state.end() || !it->is_string()) {
    throw RwsError(fmt::format("{}: the reply's state has no '{}'", what, field));
  }
  return it->get<std::string>();
}

std::string state_reply(const char* base, json state) {
  json j = {{"_links", {{"base", {{"href", fmt::format("http://localhost/{}", base)}}}}},
            {"_embedded", {{"_state", json::array({std::move(state)})}}}};
  return j.dump();
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string url_decode(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') {
      out.push_back(' ');
    } else if (s[i] == '%') {
      if (i + 2 >= s.size()) {
        throw RwsError(fmt::format("form: '%' without two hex digits in '{}'", s.substr(0, 64)));
      }
      const int hi = hex_digit(s[i + 1]), lo = hex_digit(s[i + 2]);
      if (hi < 0 || lo < 0) {
        throw RwsError(fmt::format("form: bad escape in '{}'", s.substr(0, 64)));
      }
      out.push_back(static_cast<char>(hi * 16 + lo));
      i += 2;
    } else {
      out.push_back(s[i]);
    }
  }
  return out;
}

}  // namespace

std::string url_encode(std::string_view s) {
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '_' || c == '.' || c == '~') {
      out.push_back(c);
    } else if (c == ' ') {
      out.push_back('+');
    } else {
      out += fmt::format("%{:02X}", u);
    }
  }
  return out;
}

std::string form_encode(const Form& form) {
  std::string out;
  for (const auto& [k, v] : form) {
    if (!out.empty()) out.push_back('&');
    out += url_encode(k) + "=" + url_encode(v);
  }
  return out;
}

Form parse_form(std::string_view body) {
  if (body.size() > kMaxFormBytes) {
    throw RwsError(
        fmt::format("form: {} bytes, more than the {} allowed", body.size(), kMaxFormBytes));
  }
  Form form;
  std::size_t start = 0;
  while (start <= body.size()) {
    const std::size_t amp = body.find('&', start);
    const std::string_view pair =
        body.substr(start, amp == std::string_view::npos ? std::string_view::npos : amp - start);
    if (!pair.empty()) {
      const std::size_t eq = pair.find('=');
      std::string key = url_decode(pair.substr(0, eq));
      std::string value =
          eq == std::string_view::npos ? std::string() : url_decode(pair.substr(eq + 1));
      if (key.empty()) throw RwsError("form: a value without a key");
      if (form_value(form, key)) throw RwsError(fmt::format("form: '{}' given twice", key));
      form.emplace_back(std::move(key), std::move(value));
    }
    if (amp == std::string_view::npos) break;
    start = amp + 1;
  }
  return form;
}

std::optional<std::string> form_value(const Form& form, std::string_view key) {
  for (const auto& [k, v] : form) {
    if (k == key) return v;
  }
  return std::nullopt;
}

std::pair<std::string, std::string> split_target(std::string_view target) {
  const std::size_t q = target.find('?');
  if (q == std::string_view::npos) return {std::string(target), {}};
  return {std::string(target.substr(0, q)), std::string(target.substr(q + 1))};
}

Request get_controller_state() { return {"GET", "/rw/panel/ctrlstate?json=1", {}}; }
Request get_operation_mode() { return {"GET", "/rw/panel/opmode?json=1", {}}; }
Request get_execution_state() { return {"GET", "/rw/rapid/execution?json=1", {}}; }
Request set_motors(bool on) {
  return {"POST", "/rw/panel/ctrlstate?action=setctrlstate",
          form_encode({{"ctrl-state", on ? "motoron" : "motoroff"}})};
}
Request start_rapid() {
  return {"POST", "/rw/rapid/execution?action=start",
          form_encode({{"regain", "continue"},
                       {"execmode", "continue"},
                       {"cycle", "forever"},
                       {"condition", "none"},
                       {"stopatbp", "disabled"},
                       {"alltaskbytsp", "false"}})};
}
Request stop_rapid() {
  return {"POST", "/rw/rapid/execution?action=stop", form_encode({{"stopmode", "stop"}})};
}
Request reset_program_pointer() { return {"POST", "/rw/rapid/execution?action=resetpp", {}}; }

Request get_rapid_variable(std::string_view task, std::string_view module, std::string_view name) {
  return {"GET",
          fmt::format("/rw/rapid/symbol/data/RAPID/{}/{}/{}?json=1", url_encode(task),
                      url_encode(module), url_encode(name)),
          {}};
}
Request set_rapid_variable(std::string_view task, std::string_view module, std::string_view name,
                           std::string_view value) {
  return {"POST",
          fmt::format("/rw/rapid/symbol/data/RAPID/{}/{}/{}?action=set", url_encode(task),
                      url_encode(module), url_encode(name)),
          form_encode({{"value", std::string(value)}})};
}
Request logout() { return {"GET", "/logout", {}}; }

const char* to_string(ControllerState s) {
  switch (s) {
    case ControllerState::init:
      return "init";
    case ControllerState::motoroff:
      return "motoroff";
    case ControllerState::motoron:
      return "motoron";
    case ControllerState::guardstop:
      return "guardstop";
    case ControllerState::emergencystop:
      return "emergencystop";
    case ControllerState::emergencystopreset:
      return "emergencystopreset";
    case ControllerState::sysfail:
      return "sysfail";
  }
  return "?";
}

const char* to_string(ExecutionState s) {
  return s == ExecutionState::running ? "running" : "stopped";
}

const char* to_string(OperationMode m) {
  switch (m) {
    case OperationMode::init:
      return "INIT";
    case OperationMode::automatic:
      return "AUTO";
    case OperationMode::manual_reduced:
      return "MANR";
    case OperationMode::manual_full:
      return "MANF";
    case OperationMode::auto_change_request:
      return "AUTO_CH";
  }
  return "?";
}

std::optional<ControllerState> controller_state_from(std::string_view w) {
  for (ControllerState s :
       {ControllerState::init, ControllerState::motoroff, ControllerState::motoron,
        ControllerState::guardstop, ControllerState::emergencystop,
        ControllerState::emergencystopreset, ControllerState::sysfail}) {
    if (w == to_string(s)) return s;
  }
  return std::nullopt;
}

std::optional<ExecutionState> execution_state_from(std::string_view w) {
  if (w == "running") return ExecutionState::running;
  if (w == "stopped") return ExecutionState::stopped;
  return std::nullopt;
}

std::optional<OperationMode> operation_mode_from(std::string_view w) {
  for (OperationMode m :
       {OperationMode::init, OperationMode::automatic, OperationMode::manual_reduced,
        OperationMode::manual_full, OperationMode::auto_change_request}) {
    if (w == to_string(m)) return m;
  }
  return std::nullopt;
}

ControllerState parse_controller_state(std::string_view body) {
  constexpr const char* what = "controller state";
  const std::string word =
      string_field(first_state(parse_json(body, what), what), "ctrlstate", what);
  const auto s = controller_state_from(word);
  if (!s) throw RwsError(fmt::format("{}: unknown state '{}'", what, word.substr(0, 40)));
  return *s;
}

OperationMode parse_operation_mode(std::string_view body) {
  constexpr const char* what = "operation mode";
  const std::string word = string_field(first_state(parse_json(body, what), what), "opmode", what);
  const auto m = operation_mode_from(word);
  if (!m) throw RwsError(fmt::format("{}: unknown mode '{}'", what, word.substr(0, 40)));
  return *m;
}

ExecutionState parse_execution_state(std::string_view body) {
  constexpr const char* what = "RAPID execution state";
  const std::string word =
      string_field(first_state(parse_json(body, what), what), "ctrlexecstate", what);
  const auto s = execution_state_from(word);
  if (!s) throw RwsError(fmt::format("{}: unknown state '{}'", what, word.substr(0, 40)));
  return *s;
}

std::string parse_rapid_variable(std::string_view body) {
  constexpr const char* what = "RAPID variable";
  return string_field(first_state(parse_json(body, what), what), "value", what);
}

std::string parse_error_message(std::string_view body) {
  try {
    const json j = parse_json(body, "error");
    const json& s = first_state(j, "error");
    if (const auto m = s.find("msg"); m != s.end() && m->is_string()) {
      return m->get<std::string>().substr(0, 200);
    }
  } catch (const RwsError&) {
  }
  return {};
}

std::string controller_state_reply(ControllerState s) {
  return state_reply(
      "rw/panel/",
      {{"_type", "pnl-ctrlstate"}, {"_title", "ctrlstate"}, {"ctrlstate", to_string(s)}});
}

std::string operation_mode_reply(OperationMode m) {
  return state_reply("rw/panel/",
                     {{"_type", "pnl-opmode"}, {"_title", "opmode"}, {"opmode", to_string(m)}});
}

std::string execution_state_reply(ExecutionState s) {
  return state_reply("rw/rapid/", {{"_type", "rap-execution"},
                                   {"_title", "execution"},
                                   {"ctrlexecstate", to_string(s)},
                                   {"cycle", "forever"}});
}

std::string rapid_variable_reply(std::string_view task, std::string_view module,
                                 std::string_view name, std::string_view value) {
  return state_reply("rw/rapid/symbol/data/",
                     {{"_type", "rap-data"},
                      {"_title", fmt::format("RAPID/{}/{}/{}", task, module, name)},
                      {"value", std::string(value)}});
}

std::string error_reply(long code, std::string_view message) {
  return state_reply("", {{"_type", "status"}, {"code", code}, {"msg", std::string(message)}});
}

}  // namespace testbed::protocols::rws
