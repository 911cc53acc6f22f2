#pragma once
// The client end of ABB Robot Web Services 1.0: cpp-httplib's HTTP client, digest
// authentication (RFC 2617, qop=auth: protocols/rws/digest.h; a refused password is not
// retried), bounded connect/read/write timeouts, and RWS's session cookies
// kept between calls (RWS 1.0 opens a session for every request that authenticates without
// one, and a controller keeps at most 70). The requests and replies are protocols/rws's.
// Errors are AbbError with the cause in words: refused credentials, no answer, what the
// controller said.
#include <chrono>
#include <memory>
#include <stdexcept>
#include <string>

#include "protocols/rws/rws_codec.h"

namespace httplib {
class Client;
}

namespace testbed::hal::abb {

class AbbError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RwsReply {
  int status = 0;
  std::string body;
};

class RwsClient {
 public:
  RwsClient(std::string host, std::uint16_t port, std::string user, std::string password,
            std::chrono::milliseconds timeout);
  ~RwsClient();
  RwsClient(const RwsClient&) = delete;
  RwsClient& operator=(const RwsClient&) = delete;

  // One call; throws AbbError when there is no answer, the credentials are refused (401), or
  // the status is not `expected` (the controller's own message quoted).
  RwsReply call(const protocols::rws::Request& request, int expected);
  // The status whatever it is (no throw on a refusal; still throws on no answer or a 401).
  RwsReply call_any(const protocols::rws::Request& request);

  protocols::rws::ControllerState controller_state();
  protocols::rws::OperationMode operation_mode();
  protocols::rws::ExecutionState execution_state();

  // Ends the RWS session; best effort.
  void logout();
  std::string where() const;  // "RWS 192.168.125.1:80"

 private:
  std::string host_;
  std::uint16_t port_;
  std::string user_, password_;
  std::unique_ptr<httplib::Client> http_;
  unsigned nonce_count_ = 0;
  std::string cookie_;
};

}  // namespace testbed::hal::abb
