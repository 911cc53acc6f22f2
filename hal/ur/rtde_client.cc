#include "hal/ur/rtde_client.h"

#include <fmt/format.h>

namespace testbed::hal::ur {

namespace rtde = protocols::rtde;
using net::IoStatus;
using std::chrono::milliseconds;

void RtdeClient::connect(const std::string& host, std::uint16_t port, milliseconds timeout) {
  address_ = fmt::format("{}:{}", host, port);
  timeout_ = timeout;
  try {
    stream_ = net::TcpStream::connect(host, port, timeout);
  } catch (const net::NetError& e) {
    throw UrError(fmt::format("RTDE {}", e.what()));
  }
  for (const std::uint16_t version : {std::uint16_t{2}, std::uint16_t{1}}) {
    const rtde::Package reply = request(rtde::encode(rtde::ProtocolVersionRequest{version}),
                                        rtde::PackageType::request_protocol_version);
    if (rtde::parse_accepted(reply.payload)) {
      protocol_version_ = version;
      return;
    }
  }
  throw UrError(
      fmt::format("RTDE {}: the controller accepts neither protocol version 2 nor 1", address_));
}

void RtdeClient::send(const rtde::Bytes& package) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (const IoStatus s = stream_.write_all(package.data(), package.size(), timeout_);
      s != IoStatus::ok) {
    throw UrError(fmt::format("RTDE {}: send: {}", address_, net::to_string(s)));
  }
}

void RtdeClient::keep_message(const rtde::Package& p) {
  try {
    const rtde::TextMessage m = rtde::parse_text_message(p.payload);
    std::lock_guard<std::mutex> lock(messages_mutex_);
    if (messages_.size() < 1000) messages_.push_back(fmt::format("{}: {}", m.source, m.message));
  } catch (const rtde::WireError&) {
    // A v1 controller's message layout; not worth a fault.
  }
}

rtde::Package RtdeClient::request(const rtde::Bytes& package, rtde::PackageType reply_type) {
  send(package);
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  for (int i = 0; i < 10000; ++i) {
    const auto left =
        std::chrono::duration_cast<milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) break;
    const auto p = receive(left);
    if (!p) break;
    if (p->type == reply_type) return *p;
    if (p->type == rtde::PackageType::text_message) keep_message(*p);
    // Data packages of an earlier start can still be in flight: skipped.
  }
  throw UrError(fmt::format("RTDE {}: no reply to '{}' within {} ms (is this a UR controller?)",
                            address_, rtde::to_string(reply_type), timeout_.count()));
}

std::optional<rtde::Package> RtdeClient::receive(milliseconds timeout) {
  std::uint8_t header[rtde::kHeaderSize];
  const IoStatus s = stream_.read_exact(header, sizeof header, timeout);
  if (s == IoStatus::timeout) return std::nullopt;
  if (s != IoStatus::ok) throw UrError(fmt::format("RTDE {}: {}", address_, net::to_string(s)));
  try {
    const std::size_t size = rtde::package_size(header);
    rtde::Bytes bytes(header, header + sizeof header);
    bytes.resize(size);
    if (size > rtde::kHeaderSize) {
      const IoStatus body =
          stream_.read_exact(bytes.data() + rtde::kHeaderSize, size - rtde::kHeaderSize, timeout_);
      if (body != IoStatus::ok) {
        throw UrError(fmt::format("RTDE {}: package body: {}", address_, net::to_string(body)));
      }
    }
    return rtde::decode_package(bytes);
  } catch (const rtde::WireError& e) {
    throw RtdeMalformedError(fmt::format("RTDE {}: malformed package: {}", address_, e.what()));
  }
}

rtde::ControllerVersion RtdeClient::controller_version() {
  const rtde::Package p =
      request(rtde::encode_get_version_request(), rtde::PackageType::get_urcontrol_version);
  try {
    return rtde::parse_controller_version(p.payload);
  } catch (const rtde::WireError& e) {
    throw UrError(fmt::format("RTDE {}: version reply: {}", address_, e.what()));
  }
}

namespace {

// The names the controller could not serve, for the message.
std::string refused_fields(const std::vector<std::string>& names, const rtde::SetupReply& reply) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < reply.types.size(); ++i) {
    if (reply.types[i] == "NOT_FOUND" || reply.types[i] == "IN_USE") {
      out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", names[i],
                         reply.types[i] == "IN_USE" ? "in use by another RTDE client"
                                                    : "not known to this controller");
    }
  }
  return out;
}

rtde::Recipe recipe_from(const std::vector<std::string>& names, const rtde::SetupReply& reply,
                         const std::string& address, const char* what) {
  const auto types = reply.field_types();
  if (reply.types.size() != names.size() || !types || reply.recipe_id == 0) {
    const std::string refused = refused_fields(names, reply);
    throw UrError(fmt::format("RTDE {}: {} refused{}{}", address, what, refused.empty() ? "" : ": ",
                              refused));
  }
  return {reply.recipe_id, names, *types};
}

}  // namespace

rtde::Recipe RtdeClient::setup_outputs(const std::vector<std::string>& names, double frequency_hz) {
  const rtde::Package p =
      request(rtde::encode(rtde::SetupOutputsRequest{frequency_hz, names}, protocol_version_),
              rtde::PackageType::setup_outputs);
  rtde::SetupReply reply = rtde::parse_setup_reply(p.payload, protocol_version_);
  if (protocol_version_ < 2) reply.recipe_id = 1;  // v1 has one unnamed output recipe
  return recipe_from(names, reply, address_,
                     fmt::format("the output recipe at {} Hz", frequency_hz).c_str());
}

rtde::Recipe RtdeClient::setup_inputs(const std::vector<std::string>& names) {
  const rtde::Package p =
      request(rtde::encode(rtde::SetupInputsRequest{names}), rtde::PackageType::setup_inputs);
  return recipe_from(names, rtde::parse_setup_reply(p.payload, protocol_version_), address_,
                     "the input recipe");
}

void RtdeClient::start() {
  if (!rtde::parse_accepted(request(rtde::Bytes{0, 3, 'S'}, rtde::PackageType::start).payload)) {
    throw UrError(fmt::format("RTDE {}: start refused", address_));
  }
}

void RtdeClient::pause() { send(rtde::Bytes{0, 3, 'P'}); }

bool RtdeClient::send_inputs(const rtde::Recipe& recipe, const std::vector<rtde::Value>& values) {
  try {
    send(rtde::encode_data(recipe, values, true));
    return true;
  } catch (const UrError&) {
    return false;
  }
}

std::vector<std::string> RtdeClient::take_messages() {
  std::lock_guard<std::mutex> lock(messages_mutex_);
  std::vector<std::string> out;
  out.swap(messages_);
  return out;
}

void RtdeClient::close() { stream_.close(); }

}  // namespace testbed::hal::ur
