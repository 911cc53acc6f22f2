#include "virtual/ur/rtde_server.h"

#include <fmt/format.h>

#include <cmath>
#include <system_error>

#include "net/deadline.h"

#include "virtual/cycle_pacer.h"
#include "virtual/ur/output_fields.h"

namespace testbed::virtual_peer::ur {

namespace rtde = protocols::rtde;
using net::IoStatus;
using std::chrono::milliseconds;

namespace {
constexpr milliseconds kPoll{50};
constexpr milliseconds kWriteTimeout{500};
// A package must be whole within this time of its first byte: a deadline per package, not per
// byte, so a client that trickles bytes cannot hold a session half-read.
constexpr milliseconds kPackageDeadline{1000};
}  // namespace

RtdeSession::RtdeSession(int id, net::TcpStream stream, RtdeHost& host)
    : id_(id), stream_(std::move(stream)), host_(host) {}

void RtdeSession::run() {
  running_ = true;
  try {
    streamer_ = std::thread([this] { stream_loop(); });
  } catch (const std::system_error& e) {
    host_.log(
        fmt::format("rtde[{}]: no thread for the output stream ({}); closing", id_, e.what()));
    return;
  }
  try {
    read_loop();
  } catch (const std::exception& e) {
    host_.log(fmt::format("rtde[{}]: {}; closing", id_, e.what()));
  }
  running_ = false;
  stream_.shutdown();
  streamer_.join();
  // The client is gone: its registers are free for the next one (as on the robot).
  host_.release_inputs(id_);
}

void RtdeSession::send(const rtde::Bytes& package) {
  std::lock_guard<std::mutex> lock(write_mutex_);
  if (stream_.write_all(package.data(), package.size(), kWriteTimeout) != IoStatus::ok) {
    running_ = false;
  }
}

void RtdeSession::refuse(const std::string& message) {
  host_.log(fmt::format("rtde[{}]: {}", id_, message));
  if (protocol_version_ >= 2) {
    send(rtde::encode(rtde::TextMessage{message.substr(0, 255), "RTDE", rtde::TextMessage::error}));
  }
}

bool RtdeSession::read_package(rtde::Bytes& bytes) {
  std::uint8_t header[rtde::kHeaderSize];
  std::size_t got = 0;
  while (running_ && host_.serving()) {
    const IoStatus s = stream_.read_some(header, sizeof header, got, kPoll);
    if (s == IoStatus::timeout) continue;
    if (s != IoStatus::ok) return false;  // hung up (the usual end) or reset
    break;
  }
  if (got == 0) return false;
  const auto deadline = std::chrono::steady_clock::now() + kPackageDeadline;
  // The rest of the package, by the deadline; a client that hangs up mid-package just ends.
  const auto rest = [&](std::uint8_t* data, std::size_t n, const char* what) {
    const IoStatus s = stream_.read_exact(data, n, milliseconds(net::remaining_ms(deadline)));
    if (s == IoStatus::timeout) {
      host_.log(fmt::format("rtde[{}]: {} not complete within {} ms of its first byte; closing",
                            id_, what, kPackageDeadline.count()));
    }
    return s == IoStatus::ok;
  };
  if (got < sizeof header && !rest(header + got, sizeof header - got, "a package header")) {
    return false;
  }
  const std::size_t size = rtde::package_size(header);
  bytes.assign(header, header + sizeof header);
  bytes.resize(size);
  return size <= rtde::kHeaderSize ||
         rest(bytes.data() + rtde::kHeaderSize, size - rtde::kHeaderSize, "a package");
}

void RtdeSession::read_loop() {
  rtde::Bytes bytes;
  while (running_ && host_.serving()) {
    try {
      if (!read_package(bytes)) break;
      handle(rtde::decode_package(bytes));
    } catch (const rtde::WireError& e) {
      // A stream out of step cannot be resynchronised: the controller drops the client.
      host_.log(fmt::format("rtde[{}]: malformed package ({}); closing", id_, e.what()));
      break;
    }
  }
}

void RtdeSession::handle(const rtde::Package& p) {
  switch (p.type) {
    case rtde::PackageType::request_protocol_version: {
      const auto v = rtde::parse_protocol_version_request(p.payload).version;
      const bool ok = v == 1 || v == 2;
      if (ok) protocol_version_ = v;
      send(rtde::encode_accepted(p.type, ok));
      return;
    }
    case rtde::PackageType::get_urcontrol_version:
      send(rtde::encode(host_.controller_version()));
      return;
    case rtde::PackageType::setup_outputs: {
      const rtde::SetupOutputsRequest r =
          rtde::parse_setup_outputs_request(p.payload, protocol_version_);
      rtde::SetupReply reply;
      rtde::Recipe recipe;
      bool usable = !r.names.empty();
      for (const std::string& name : r.names) {
        const auto type = rtde::output_field_type(name);
        reply.types.emplace_back(type ? std::string(rtde::type_name(*type)) : "NOT_FOUND");
        if (type) {
          recipe.names.push_back(name);
          recipe.types.push_back(*type);
        } else {
          usable = false;
        }
      }
      const double max_hz = host_.controller_rate_hz();
      int divisor = 1;
      if (protocol_version_ >= 2) {
        if (!(r.frequency_hz > 0.0) || r.frequency_hz > max_hz + 1e-9) {
          refuse(fmt::format("setup outputs: frequency {} Hz is not in (0, {}] Hz", r.frequency_hz,
                             max_hz));
          usable = false;
          reply.types.clear();
        } else {
          divisor = std::max(1, static_cast<int>(std::lround(max_hz / r.frequency_hz)));
        }
      }
      if (usable) {
        std::lock_guard<std::mutex> lock(recipe_mutex_);
        recipe.id = 1;  // one output recipe per client
        output_recipe_ = recipe;
        output_divisor_ = divisor;
        output_configured_ = true;
        reply.recipe_id = recipe.id;
      }
      send(rtde::encode(reply, rtde::PackageType::setup_outputs, protocol_version_));
      return;
    }
    case rtde::PackageType::setup_inputs: {
      const rtde::SetupInputsRequest r = rtde::parse_setup_inputs_request(p.payload);
      rtde::SetupReply reply;
      rtde::Recipe recipe;
      bool usable = !r.names.empty();
      std::vector<std::string> known;
      for (const std::string& name : r.names) {
        const auto type = rtde::input_field_type(name);
        if (!type) usable = false;
        reply.types.emplace_back(type ? std::string(rtde::type_name(*type)) : "NOT_FOUND");
        if (type) {
          recipe.names.push_back(name);
          recipe.types.push_back(*type);
          known.push_back(name);
        }
      }
      if (usable) {
        const std::vector<std::string> claims = host_.claim_inputs(id_, known);
        for (std::size_t i = 0; i < claims.size(); ++i) {
          if (!claims[i].empty()) {
            reply.types[i] = claims[i];
            usable = false;
          }
        }
      }
      if (usable) {
        std::lock_guard<std::mutex> lock(recipe_mutex_);
        recipe.id = static_cast<std::uint8_t>(input_recipes_.size() + 1);
        input_recipes_.push_back(recipe);
        reply.recipe_id = recipe.id;
      }
      send(rtde::encode(reply, rtde::PackageType::setup_inputs, protocol_version_));
      return;
    }
    case rtde::PackageType::start: {
      bool ok;
      {
        std::lock_guard<std::mutex> lock(recipe_mutex_);
        ok = output_configured_;
      }
      if (!ok) refuse("start: no output recipe has been set up");
      send(rtde::encode_accepted(p.type, ok));
      if (ok) streaming_ = true;
      return;
    }
    case rtde::PackageType::pause:
      streaming_ = false;
      send(rtde::encode_accepted(p.type, true));
      return;
    case rtde::PackageType::data_package: {
      const std::uint8_t id = rtde::data_recipe_id(p.payload);
      rtde::Recipe recipe;
      {
        std::lock_guard<std::mutex> lock(recipe_mutex_);
        if (id == 0 || id > input_recipes_.size()) {
          throw rtde::WireError(
              fmt::format("data package for input recipe {}, which was never "
                          "set up",
                          int{id}));
        }
        recipe = input_recipes_[id - 1];
      }
      host_.write_inputs(recipe.names, rtde::parse_data(recipe, p.payload, true));
      return;
    }
    case rtde::PackageType::text_message: {
      const rtde::TextMessage m = rtde::parse_text_message(p.payload);
      host_.log(fmt::format("rtde[{}] client message ({}): {}", id_, m.source, m.message));
      return;
    }
  }
}

void RtdeSession::stream_loop() {
  request_realtime_priority(60);
  std::uint64_t seen = 0;
  ControllerSnapshot snapshot;
  std::vector<FieldReader> readers;
  rtde::Recipe recipe;
  std::vector<rtde::Value> values;
  while (running_) {
    if (!host_.serving()) {
      running_ = false;
      stream_.shutdown();
      break;
    }
    if (!host_.wait_cycle(seen, snapshot, kPoll)) continue;
    if (!streaming_) continue;
    int divisor;
    {
      std::lock_guard<std::mutex> lock(recipe_mutex_);
      if (recipe.names != output_recipe_.names) {
        readers = compile_output_recipe(output_recipe_.names);
      }
      recipe = output_recipe_;
      divisor = output_divisor_;
    }
    if (snapshot.cycle % static_cast<std::uint64_t>(divisor) != 0) continue;
    if (host_.take_dropped_packet()) continue;
    if (const double delay = host_.take_packet_delay_s(); delay > 0.0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    }
    values.clear();
    for (const FieldReader& r : readers) values.push_back(r(snapshot));
    send(rtde::encode_data(recipe, values, protocol_version_ >= 2));
  }
}

}  // namespace testbed::virtual_peer::ur
