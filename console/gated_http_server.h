#pragma once
// cpp-httplib's Server (Debian 12: 0.11.4) behind the request gate (request_gate.h).
//
// Why not httplib's own pool: it hands each accepted socket to one of its threads at once, and
// its read timeout restarts with every byte, so 16 clients sending a header byte a second held
// all 16 threads for ever and Stop was never read. Why this way: httplib keeps its accept loop,
// bind and routing, and the virtual process_and_close_socket(sock) (the one hook that receives
// the accepted socket; the SSL server overrides it too) passes the socket to the gate instead.
// The task queue runs that hand-over inline on the accept thread, so httplib's threads are
// never used. A worker of the gate then runs httplib's process_request (protected, for
// subclasses) on a stream of the gathered bytes whose reads end at the request's deadline:
// one request per connection (keep-alive off), so a connection never waits in a worker for its
// next request either.
#include <httplib.h>

#include "console/request_gate.h"

namespace testbed::console {

class GatedHttpServer : public httplib::Server {
 public:
  explicit GatedHttpServer(GateLimits limits);
  ~GatedHttpServer() override;

  // After httplib::Server::stop(): closes the connections still waiting and ends those in
  // service (their event streams too), joining the gate's threads.
  void stop_connections();

 private:
  bool process_and_close_socket(socket_t sock) override;
  void serve(GatedConnection& connection);

  RequestGate gate_;
};

}  // namespace testbed::console
