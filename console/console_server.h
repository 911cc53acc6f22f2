#pragma once
// `testbed console`: seed 2's test GUI (thesis 4.1, figure 4.2) as a local web page. The
// server offers the scenarios folder, starts one run at a time as a child `testbed run` with
// the operator's parameters, stops it the way Ctrl-C does, and pushes the run's live data to
// the page as Server-Sent Events (tailing the run folder, run_tail.h).
//   GET  /                   the page (console/static)
//   GET  /static/...         its scripts and styles, and the chart library (dygraphs)
//   GET  /api/status         the rig (each device's backend and light), the run's state
//   GET  /api/scenarios      the scenarios with their operator parameters and limits
//   GET  /api/events         text/event-stream: state, samples, capture, ink, frame, output
//   POST /api/run            {"scenario": ID, "params": {...}}   (token; 409 while running)
//   POST /api/stop                                                (token)
//   GET  /runs/<run>/...     the run folders (report.html, captures, frames)
//   GET  /scenario-files/... the scenarios' images (drawings)
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

namespace testbed::console {

struct ConsoleOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: a free port
  std::filesystem::path scenarios_dir = "scenarios";
  std::filesystem::path runs_dir = "renders/console";
  bool allow_remote = false;
  std::filesystem::path testbed_binary;  // empty: this executable (/proc/self/exe)
  std::string token;                     // empty: a fresh random one
  double stop_grace_s = 10.0;            // SIGINT, then SIGKILL after this
  // A whole request (head and body) must arrive within this from its connection's accept; a
  // slower client is closed (request_gate.h), so drippers cannot hold the server.
  double request_deadline_s = 10.0;
  double poll_hz = 30.0;  // the most the run folder is read (and events sent) a second
  // What the registry says of a backend (summary, simulated): the app fills it from
  // hal/backends so the console needs no change when a backend is added.
  std::function<nlohmann::json(const std::string& backend)> describe_backend;
};

class ConsoleServer {
 public:
  explicit ConsoleServer(ConsoleOptions options);
  ~ConsoleServer();
  ConsoleServer(const ConsoleServer&) = delete;
  ConsoleServer& operator=(const ConsoleServer&) = delete;

  // Binds host:port (throws std::runtime_error naming the address when it cannot, or when a
  // non-loopback host lacks allow_remote); returns the port.
  int bind();
  // Serves until stop() (from any thread).
  void serve();
  // Stops a running run (bounded), ends every event stream, stops serving.
  void stop();
  const std::string& token() const;
  // http://host:port/?token=...
  std::string url() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The command: prints "console URL" first, serves until SIGINT/SIGTERM, stops the run it
// started. Returns the exit code: 130 after SIGINT/SIGTERM (as `testbed run`), 2 bad options.
int run_console(ConsoleOptions options);

}  // namespace testbed::console
