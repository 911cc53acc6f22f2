#include "console/request_guard.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

namespace testbed::console {

std::string make_token() {
  unsigned char bytes[16];
  const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open /dev/urandom for the console's token");
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::read(fd, bytes + got, sizeof bytes - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got != sizeof bytes) throw std::runtime_error("short read from /dev/urandom");
  static const char* kHex = "0123456789abcdef";
  std::string token;
  for (unsigned char b : bytes) {
    token += kHex[b >> 4];
    token += kHex[b & 15];
  }
  return token;
}

bool constant_time_equal(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return diff == 0;
}

namespace {

// "[::1]:8080" -> {"::1", "8080"}, "localhost" -> {"localhost", ""}.
std::pair<std::string, std::string> split_host_port(const std::string& host_port) {
  if (!host_port.empty() && host_port.front() == '[') {
    const auto end = host_port.find(']');
    if (end == std::string::npos) return {host_port, ""};
    const std::string rest = host_port.substr(end + 1);
    return {host_port.substr(1, end - 1), rest.starts_with(":") ? rest.substr(1) : rest};
  }
  const auto colon = host_port.rfind(':');
  if (colon == std::string::npos) return {host_port, ""};
  return {host_port.substr(0, colon), host_port.substr(colon + 1)};
}

}  // namespace

bool origin_is_this_console(const std::string& origin, const std::string& host_header) {
  if (origin == "http://" + host_header) return true;
  // The page the console serves for any of its loopback names (127.0.0.1, localhost, [::1])
  // is the console's own page, whatever name the request's Host uses: the same port, the
  // Host itself a loopback one (so a rebound name still gets nothing).
  if (!origin.starts_with("http://") || !loopback_host_header(host_header)) return false;
  const auto [origin_host, origin_port] = split_host_port(origin.substr(7));
  const bool loopback_name =
      origin_host == "127.0.0.1" || origin_host == "localhost" || origin_host == "::1";
  return loopback_name && origin_port == split_host_port(host_header).second;
}

std::optional<std::string> refuse_robot_request(const GuardInput& in, const std::string& token) {
  // A browser tells where a request comes from; a page of another origin is refused first, so
  // a guessed or leaked token is no use to it.
  if (!in.origin.empty() && !origin_is_this_console(in.origin, in.host)) {
    return "cross-origin request refused (Origin " + in.origin + " is not this console)";
  }
  if (!in.fetch_site.empty() && in.fetch_site != "same-origin" && in.fetch_site != "none") {
    return "cross-site request refused (Sec-Fetch-Site: " + in.fetch_site + ")";
  }
  const std::string& given = !in.token_header.empty() ? in.token_header : in.token_query;
  if (given.empty()) {
    return "this endpoint moves the robot: it needs the console's token (X-Testbed-Token header "
           "or ?token=, printed when the console started)";
  }
  if (!constant_time_equal(given, token)) return "wrong token";
  return std::nullopt;
}

bool loopback_host_header(const std::string& host_header) {
  std::string host = host_header;
  if (!host.empty() && host.front() == '[') {  // [::1]:port
    const auto end = host.find(']');
    if (end == std::string::npos) return false;
    host = host.substr(1, end - 1);
  } else if (const auto colon = host.rfind(':'); colon != std::string::npos) {
    host = host.substr(0, colon);
  }
  return is_loopback_host(host);
}

bool is_loopback_host(const std::string& host) {
  if (host == "localhost" || host == "::1") return true;
  // A real dotted quad in 127.0.0.0/8 ("127.0.0.1.evil.example" is a name, not an address).
  in_addr a{};
  return ::inet_pton(AF_INET, host.c_str(), &a) == 1 && (ntohl(a.s_addr) >> 24) == 127;
}

}  // namespace testbed::console
