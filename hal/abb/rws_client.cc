#include "hal/abb/rws_client.h"

#include <fmt/format.h>
#include <httplib.h>

#include <map>
#include <random>

#include "protocols/rws/digest.h"

namespace testbed::hal::abb {

namespace rws = protocols::rws;

RwsClient::RwsClient(std::string host, std::uint16_t port, std::string user, std::string password,
                     std::chrono::milliseconds timeout)
    : host_(std::move(host)), port_(port), user_(std::move(user)) {
  http_ = std::make_unique<httplib::Client>(host_, port_);
  const auto sec = static_cast<time_t>(timeout.count() / 1000);
  const auto usec = static_cast<time_t>((timeout.count() % 1000) * 1000);
  http_->set_connection_timeout(sec, usec);
  http_->set_read_timeout(sec, usec);
  http_->set_write_timeout(sec, usec);
  http_->set_keep_alive(true);
  password_ = std::move(password);
}

RwsClient::~RwsClient() = default;

std::string RwsClient::where() const { return fmt::format("RWS {}:{}", host_, port_); }

RwsReply RwsClient::call_any(const rws::Request& request) {
  const auto send = [&](const std::string& authorization) {
    httplib::Headers headers{{"Accept", "application/json"}};
    if (!cookie_.empty()) headers.emplace("Cookie", cookie_);
    if (!authorization.empty()) headers.emplace("Authorization", authorization);
    httplib::Result res =
        request.method == "POST"
            ? http_->Post(request.target.c_str(), headers, request.body, rws::kFormContentType)
            : http_->Get(request.target.c_str(), headers);
    if (!res) {
      throw AbbError(fmt::format("{}: {} {}: no answer ({})", where(), request.method,
                                 rws::split_target(request.target).first,
                                 httplib::to_string(res.error())));
    }
    return res;
  };
  httplib::Result res = send({});
  if (res->status == 401) {
    // Digest authentication (RFC 2617, qop=auth), answered once: a refused password is not
    // tried again (the controller logs every failed login).
    if (const auto challenge =
            rws::parse_www_authenticate(res->get_header_value("WWW-Authenticate"))) {
      rws::DigestCredentials c;
      c.username = user_;
      c.realm = challenge->realm;
      c.nonce = challenge->nonce;
      c.uri = request.target;
      c.opaque = challenge->opaque;
      c.algorithm = "MD5";
      c.qop = challenge->qop.find("auth") != std::string::npos ? "auth" : "";
      c.nc = fmt::format("{:08x}", ++nonce_count_);
      c.cnonce =
          rws::md5_hex(fmt::format("{}:{}", nonce_count_, std::random_device{}())).substr(0, 16);
      c.response = rws::digest_response(user_, c.realm, password_, request.method, c.uri, c.nonce,
                                        c.nc, c.cnonce, c.qop);
      cookie_.clear();
      res = send(rws::authorization_header(c));
    }
  }
  // RWS's session: -http-session- and ABBCX, sent back on every later call.
  std::map<std::string, std::string> cookies;
  for (std::size_t i = 0, n = res->get_header_value_count("Set-Cookie"); i < n && i < 8; ++i) {
    const std::string c = res->get_header_value("Set-Cookie", i);
    const std::string pair = c.substr(0, c.find(';'));
    const std::size_t eq = pair.find('=');
    if (eq != std::string::npos && pair.size() < 512) cookies[pair.substr(0, eq)] = pair;
  }
  if (!cookies.empty()) {
    cookie_.clear();
    for (const auto& [name, pair] : cookies) cookie_ += (cookie_.empty() ? "" : "; ") + pair;
  }
  if (res->status == 401) {
    cookie_.clear();
    throw AbbError(fmt::format(
        "{} refused the credentials of user '{}' (HTTP 401): set devices.arm.abb.user and "
        "devices.arm.abb.password to a user of the controller (the default is 'Default User' / "
        "'robotics')",
        where(), user_));
  }
  if (res->body.size() > rws::kMaxReplyBytes) {
    throw AbbError(fmt::format("{}: {} reply of {} bytes, more than the {} allowed", where(),
                               request.target, res->body.size(), rws::kMaxReplyBytes));
  }
  return {res->status, res->body};
}

RwsReply RwsClient::call(const rws::Request& request, int expected) {
  RwsReply r = call_any(request);
  if (r.status != expected) {
    const std::string said = rws::parse_error_message(r.body);
    throw AbbError(fmt::format("{}: {} {} answered HTTP {}{}", where(), request.method,
                               rws::split_target(request.target).first, r.status,
                               said.empty() ? "" : ": " + said));
  }
  return r;
}

rws::ControllerState RwsClient::controller_state() {
  try {
    return rws::parse_controller_state(call(rws::get_controller_state(), 200).body);
  } catch (const rws::RwsError& e) {
    throw AbbError(fmt::format("{}: {}", where(), e.what()));
  }
}

rws::OperationMode RwsClient::operation_mode() {
  try {
    return rws::parse_operation_mode(call(rws::get_operation_mode(), 200).body);
  } catch (const rws::RwsError& e) {
    throw AbbError(fmt::format("{}: {}", where(), e.what()));
  }
}

rws::ExecutionState RwsClient::execution_state() {
  try {
    return rws::parse_execution_state(call(rws::get_execution_state(), 200).body);
  } catch (const rws::RwsError& e) {
    throw AbbError(fmt::format("{}: {}", where(), e.what()));
  }
}

void RwsClient::logout() {
  if (cookie_.empty()) return;
  try {
    call_any(rws::logout());
  } catch (const AbbError&) {
  }
  cookie_.clear();
}

}  // namespace testbed::hal::abb
