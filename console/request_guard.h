#pragma once
// Who may move the robot. The console binds loopback by default, but any page the operator's
// browser opens can send requests to loopback; so every endpoint that starts or stops a run
// needs the per-start token (printed on the terminal, in the page's own URL, never served by
// the console), and a POST from a page on another origin is refused even with it.
#include <optional>
#include <string>

namespace testbed::console {

// 16 bytes from the kernel's random source, as 32 hex digits; throws std::runtime_error.
std::string make_token();

struct GuardInput {
  std::string token_header;  // X-Testbed-Token
  std::string token_query;   // ?token=
  std::string origin;        // Origin (empty: not sent, as by curl)
  std::string host;          // Host
  std::string fetch_site;    // Sec-Fetch-Site (empty: not sent)
};

// nullopt: allowed; else the reason for a 403.
std::optional<std::string> refuse_robot_request(const GuardInput& in, const std::string& token);

// True when a browser's Origin is this console's page: "http://" + the Host header, or, for a
// loopback Host, http:// with any of 127.0.0.1, localhost, [::1] and the Host's port.
bool origin_is_this_console(const std::string& origin, const std::string& host_header);

// Equal strings in time independent of where they differ.
bool constant_time_equal(const std::string& a, const std::string& b);

// A console bound to loopback answers only requests that name a loopback host in their Host
// header ("127.0.0.1:8080", "localhost:8080", "[::1]:8080"): a page whose own name was made to
// resolve to 127.0.0.1 (DNS rebinding) names its own host there and is refused.
bool loopback_host_header(const std::string& host_header);

// True for addresses that only this machine can reach: 127.0.0.0/8, ::1, localhost.
bool is_loopback_host(const std::string& host);

}  // namespace testbed::console
