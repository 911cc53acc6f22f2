#pragma once
// ABB Robot Web Services 1.0 (IRC5, RobotWare 6), the calls the `abb` backend makes and the
// virtual IRC5 answers, without sockets: each request as method + target + form body, each
// reply body parsed. RWS 1.0 replies in XHTML by default and in JSON with `?json=1`; both ends
// here use JSON, whose RWS 1.0 shape is
//   {"_links": {...}, "_embedded": {"_state": [{"_type": "pnl-ctrlstate", "_title": "ctrlstate",
//    "ctrlstate": "motoron"}]}}
// (RWS 2.0 on OmniCore names the list "state"; the parsers read either). Bodies of POSTs are
// application/x-www-form-urlencoded. Parsing is bounded: a reply over kMaxReplyBytes, or JSON
// nested deeper than the replies are, is refused (RwsError), never parsed.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace testbed::protocols::rws {

constexpr std::size_t kMaxReplyBytes = 64 * 1024;
constexpr std::size_t kMaxFormBytes = 4096;
constexpr char kRealm[] = "validusers@robapi.abb";
constexpr char kDefaultUser[] = "Default User";
constexpr char kDefaultPassword[] = "robotics";
constexpr char kFormContentType[] = "application/x-www-form-urlencoded";

class RwsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Request {
  std::string method;  // GET | POST
  std::string target;  // path and query, e.g. /rw/panel/ctrlstate?json=1
  std::string body;    // form-encoded (POST); empty for GET
};

// --- The calls (and the status a controller answers a success with).
Request get_controller_state();   // GET /rw/panel/ctrlstate?json=1 -> 200
Request get_operation_mode();     // GET /rw/panel/opmode?json=1 -> 200
Request get_execution_state();    // GET /rw/rapid/execution?json=1 -> 200
Request set_motors(bool on);      // POST /rw/panel/ctrlstate?action=setctrlstate -> 204
Request start_rapid();            // POST /rw/rapid/execution?action=start -> 204
Request stop_rapid();             // POST /rw/rapid/execution?action=stop -> 204
Request reset_program_pointer();  // POST /rw/rapid/execution?action=resetpp -> 204
// RAPID/{task}/{module}/{name}: GET ...?json=1 -> 200, POST ...?action=set value=... -> 204.
Request get_rapid_variable(std::string_view task, std::string_view module, std::string_view name);
Request set_rapid_variable(std::string_view task, std::string_view module, std::string_view name,
                           std::string_view value);
Request logout();  // GET /logout: ends the session (RWS 1.0 keeps at most 70)

// --- States.
enum class ControllerState {
  init,
  motoroff,
  motoron,
  guardstop,
  emergencystop,
  emergencystopreset,
  sysfail
};
enum class ExecutionState { running, stopped };
enum class OperationMode { init, automatic, manual_reduced, manual_full, auto_change_request };
const char* to_string(ControllerState s);
const char* to_string(ExecutionState s);
const char* to_string(OperationMode s);  // RWS's words: AUTO, MANR, MANF, ...
std::optional<ControllerState> controller_state_from(std::string_view word);
std::optional<ExecutionState> execution_state_from(std::string_view word);
std::optional<OperationMode> operation_mode_from(std::string_view word);

// --- Reply bodies: parse (client) and write (the virtual controller). parse_* throw RwsError
// naming what is missing or malformed.
ControllerState parse_controller_state(std::string_view json);
OperationMode parse_operation_mode(std::string_view json);
ExecutionState parse_execution_state(std::string_view json);
std::string parse_rapid_variable(std::string_view json);  // its value, as RAPID writes it
// The message of an RWS error reply ({"_embedded":{"_state":[{"_type":"status","code":..,
// "msg":".."}]}}), empty when the body has none.
std::string parse_error_message(std::string_view body);

std::string controller_state_reply(ControllerState s);
std::string operation_mode_reply(OperationMode m);
std::string execution_state_reply(ExecutionState s);
std::string rapid_variable_reply(std::string_view task, std::string_view module,
                                 std::string_view name, std::string_view value);
std::string error_reply(long code, std::string_view message);

// --- Form bodies: a=b&c=d with %XX and '+' decoding; refused (RwsError) over kMaxFormBytes, with
// a key given twice, or with a bad escape.
using Form = std::vector<std::pair<std::string, std::string>>;
std::string form_encode(const Form& form);
Form parse_form(std::string_view body);
std::optional<std::string> form_value(const Form& form, std::string_view key);
std::string url_encode(std::string_view s);

// The target split into its path and query (no decoding); a target must start with '/'.
std::pair<std::string, std::string> split_target(std::string_view target);

}  // namespace testbed::protocols::rws
