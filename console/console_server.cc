#include "console/console_server.h"

#include <unistd.h>

#include <fmt/format.h>
#include <httplib.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <mutex>
#include <thread>

#include "console/child_run.h"
#include "console/event_hub.h"
#include "console/file_serving.h"
#include "console/folder_watch.h"
#include "console/gated_http_server.h"
#include "console/request_guard.h"
#include "console/run_request.h"
#include "console/run_tail.h"
#include "console/scenario_catalog.h"

namespace testbed::console {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kMaxEventStreams = 8;  // each holds a worker; the gate has 16 (request_gate.h)
constexpr int kWorkers = 16;
constexpr std::size_t kMaxBodyBytes = 64 * 1024;

// The testbed's exit codes (app/run_command.h), in the operator's words.
std::string exit_meaning(int code) {
  switch (code) {
    case 0:
      return "completed";
    case 2:
      return "bad input: nothing moved";
    case 3:
      return "safety stop";
    case 4:
      return "hardware or connection fault";
    case 6:
      return "a file could not be written (disk full?): safe stop";
    case 130:
      return "stopped (safe stop, as Ctrl-C)";
    case 137:
      return "killed (did not stop in time)";
    default:
      return fmt::format("exit code {}", code);
  }
}

std::string run_folder_name(const std::string& id) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &tm);
  return id + "_" + stamp;
}

void send_json(httplib::Response& res, int status, const json& j) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& field,
                const std::string& message) {
  send_json(res, status, {{"error", message}, {"field", field}});
}

GateLimits gate_limits(const ConsoleOptions& o) {
  GateLimits limits;
  limits.request_deadline =
      std::chrono::milliseconds(static_cast<long>(o.request_deadline_s * 1e3));
  limits.max_body_bytes = kMaxBodyBytes;
  limits.workers = kWorkers;
  return limits;
}

}  // namespace

struct ConsoleServer::Impl {
  explicit Impl(ConsoleOptions o) : options(std::move(o)), http(gate_limits(options)) {}

  ConsoleOptions options;
  std::string token;
  GatedHttpServer http;
  EventHub hub{4096};
  fs::path static_dir;
  int port = 0;
  std::atomic<int> streams{0};
  std::atomic<bool> shutting_down{false};

  std::mutex mutex;  // everything below
  std::vector<ScenarioInfo> catalog;
  std::string state = "idle";  // idle | running | stopping | ended
  std::string run_name, run_scenario;
  std::vector<std::pair<std::string, std::string>> run_devices;
  fs::path run_dir;
  std::unique_ptr<ChildRun> child;
  std::unique_ptr<RunTail> tail;
  std::optional<ChildExit> pending_exit;  // set by the child's watcher, handled by the poller
  std::optional<ChildExit> last_exit;
  std::deque<std::string> output;  // the run's recent stdout/stderr lines (readiness, errors)
  std::vector<std::string> run_overrides;
  int run_captures_planned = 0;
  std::thread poller;

  json state_json_locked() const {
    const long rows = tail ? tail->rows_seen() : 0;
    // The seed's light: red no connection, yellow connecting, green connected. The run's
    // devices are connected once its loop writes rows (every device read in each cycle).
    const std::string light =
        state == "running" || state == "stopping" ? (rows > 0 ? "green" : "yellow") : "red";
    json devices = json::array();
    for (const auto& [d, b] : run_devices) {
      json j{{"device", d}, {"backend", b}, {"light", light}};
      if (options.describe_backend) j["about"] = options.describe_backend(b);
      devices.push_back(j);
    }
    json run = nullptr;
    if (!run_name.empty()) {
      run = {{"name", run_name},
             {"scenario", run_scenario},
             {"folder_url", "/runs/" + run_name + "/"},
             {"overrides", run_overrides},
             {"captures_planned", run_captures_planned},
             {"output", std::vector<std::string>(output.begin(), output.end())}};
      if (last_exit) {
        run["exit_code"] = last_exit->code;
        run["meaning"] = exit_meaning(last_exit->code);
        std::string message;
        for (const std::string& l : last_exit->last_stderr) {
          if (!l.empty()) message += (message.empty() ? "" : "\n") + l;
        }
        run["message"] = message;
        std::error_code ec;
        if (fs::is_regular_file(run_dir / "report.html", ec)) {
          run["report_url"] = "/runs/" + run_name + "/report.html";
        }
      }
    }
    return {{"state", state}, {"run", run}, {"devices", devices}, {"light", light}};
  }

  void publish_state_locked() { hub.publish("state", state_json_locked().dump()); }

  // The poller: the run folder's tail as soon as the run writes to it (at most poll_hz times
  // a second, and at least every 100 ms), and the run's end once the child is reaped (a last
  // read first, so the final rows are in before "ended").
  void poll_loop() {
    const auto min_gap = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / std::max(1.0, options.poll_hz)));
    FolderWatch watch;
    fs::path watched;
    auto last = std::chrono::steady_clock::now();
    while (!shutting_down.load()) {
      fs::path dir;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (tail) dir = run_dir;
      }
      if (dir != watched) {
        watch.watch(dir);
        watched = dir;
      }
      watch.wait(std::chrono::milliseconds(100));
      std::this_thread::sleep_until(last + min_gap);
      last = std::chrono::steady_clock::now();
      std::lock_guard<std::mutex> lock(mutex);
      const long before = tail ? tail->rows_seen() : 0;
      if (tail) tail->poll();
      if (tail && before == 0 && tail->rows_seen() > 0) publish_state_locked();  // lights
      if (pending_exit) {
        last_exit = pending_exit;
        pending_exit.reset();
        state = "ended";
        publish_state_locked();
      }
    }
  }

  void on_child_line(bool is_stderr, const std::string& line) {
    if (line.empty()) return;
    std::lock_guard<std::mutex> lock(mutex);
    output.push_back(line);
    while (output.size() > 40) output.pop_front();
    hub.publish("output", json{{"stream", is_stderr ? "stderr" : "stdout"}, {"line", line}}.dump());
  }

  void start_run(const httplib::Request& req, httplib::Response& res) {
    if (req.body.size() > kMaxBodyBytes) return send_error(res, 413, "body", "body too large");
    std::lock_guard<std::mutex> lock(mutex);
    if (state == "running" || state == "stopping") {
      return send_error(
          res, 409, "scenario",
          fmt::format("a run is in progress ({}): stop it or wait for its end", run_name));
    }
    if (catalog.empty()) catalog = load_catalog(options.scenarios_dir);
    auto parsed = parse_start_request(req.body, catalog);
    if (auto* e = std::get_if<RequestError>(&parsed)) {
      return send_error(res, e->http_status, e->field, e->message);
    }
    const StartRequest& start = std::get<StartRequest>(parsed);
    std::string name = run_folder_name(start.scenario->id);
    for (int n = 2; fs::exists(options.runs_dir / name) && n < 1000; ++n) {
      name = run_folder_name(start.scenario->id) + "_" + std::to_string(n);
    }
    const fs::path dir = options.runs_dir / name;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) {
      return send_error(res, 500, "runs",
                        fmt::format("cannot make {}: {}", dir.string(), ec.message()));
    }
    std::vector<std::string> argv = {options.testbed_binary.string(), "run",
                                     start.scenario->file.string(), "--out", dir.string()};
    for (const std::string& o : start.overrides) {
      argv.push_back("--set");
      argv.push_back(o);
    }
    // The previous run's watcher has ended (state is not running): join it before the next.
    child.reset();
    PaperFrame paper;
    if (start.scenario->drawing.contains("paper_center_m")) {
      paper.center_x_m = start.scenario->drawing["paper_center_m"][0].get<double>();
      paper.center_y_m = start.scenario->drawing["paper_center_m"][1].get<double>();
      paper.yaw_rad = start.scenario->drawing["paper_yaw_rad"].get<double>();
    }
    tail = std::make_unique<RunTail>(dir, "/runs/" + name + "/", hub, paper);
    run_name = name;
    run_scenario = start.scenario->id;
    run_devices = start.scenario->devices;
    run_dir = dir;
    run_overrides = start.overrides;
    run_captures_planned = start.captures_planned;
    output.clear();
    last_exit.reset();
    pending_exit.reset();
    try {
      child = std::make_unique<ChildRun>(
          argv, [this](bool err, const std::string& l) { on_child_line(err, l); },
          [this](const ChildExit& e) {
            std::lock_guard<std::mutex> l(mutex);
            pending_exit = e;
          });
    } catch (const std::exception& e) {
      tail.reset();
      state = "idle";
      return send_error(res, 500, "scenario", e.what());
    }
    state = "running";
    publish_state_locked();
    send_json(res, 202,
              {{"run", name},
               {"overrides", start.overrides},
               {"captures_planned", start.captures_planned},
               {"folder_url", "/runs/" + name + "/"}});
  }

  void stop_run(httplib::Response& res) {
    std::lock_guard<std::mutex> lock(mutex);
    if (state != "running" && state != "stopping") {
      return send_error(res, 409, "run", "no run in progress");
    }
    child->stop(std::chrono::milliseconds(static_cast<long>(options.stop_grace_s * 1e3)));
    state = "stopping";
    publish_state_locked();
    send_json(res, 202, {{"run", run_name}, {"state", state}});
  }

  bool guard(const httplib::Request& req, httplib::Response& res) {
    GuardInput in{req.get_header_value("X-Testbed-Token"), req.get_param_value("token"),
                  req.get_header_value("Origin"), req.get_header_value("Host"),
                  req.get_header_value("Sec-Fetch-Site")};
    if (auto why = refuse_robot_request(in, token)) {
      send_error(res, 403, "token", *why);
      return false;
    }
    return true;
  }

  void serve_file(httplib::Response& res, const std::optional<fs::path>& file) {
    if (!file) return send_error(res, 404, "path", "no such file");
    auto body = read_file(*file);
    if (!body) return send_error(res, 404, "path", "cannot read the file");
    res.set_header("Cache-Control", "no-cache");
    res.set_content(std::move(*body), content_type(*file));
  }

  void routes() {
    if (is_loopback_host(options.host)) {
      http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
        if (loopback_host_header(req.get_header_value("Host"))) {
          return httplib::Server::HandlerResponse::Unhandled;
        }
        send_error(res, 403, "host",
                   "this console answers requests for 127.0.0.1 or localhost only (Host: " +
                       req.get_header_value("Host").substr(0, 200) + ")");
        return httplib::Server::HandlerResponse::Handled;
      });
    }
    http.Get("/", [this](const httplib::Request&, httplib::Response& res) {
      serve_file(res, resolve_inside(static_dir, "index.html"));
    });
    http.Get(R"(/static/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string rel = req.matches[1];
      if (rel == "dygraph.min.js" || rel == "dygraph.min.css") {
        return serve_file(res, find_dygraphs_file(static_dir, rel));
      }
      serve_file(res, resolve_inside(static_dir, rel));
    });
    http.Get(R"(/runs/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
      serve_file(res, resolve_inside(options.runs_dir, req.matches[1]));
    });
    http.Get(R"(/scenario-files/(.+))",
             [this](const httplib::Request& req, httplib::Response& res) {
               const auto file = resolve_inside(options.scenarios_dir, req.matches[1]);
               const std::string type = file ? content_type(*file) : "";
               if (file && type.rfind("image/", 0) != 0)
                 return send_error(res, 404, "path", "not an image");
               serve_file(res, file);
             });
    http.Get("/api/status", [this](const httplib::Request&, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(mutex);
      json j = state_json_locked();
      if (tail) j["live"] = tail->snapshot();
      send_json(res, 200, j);
    });
    http.Get("/api/scenarios", [this](const httplib::Request&, httplib::Response& res) {
      auto fresh = load_catalog(options.scenarios_dir);  // the folder may have changed
      json list = json::array();
      for (const ScenarioInfo& s : fresh) list.push_back(to_json(s, options.scenarios_dir));
      {
        std::lock_guard<std::mutex> lock(mutex);
        catalog = std::move(fresh);
      }
      send_json(
          res, 200,
          {{"scenarios_dir", fs::absolute(options.scenarios_dir).string()}, {"scenarios", list}});
    });
    http.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
      if (streams.fetch_add(1) >= kMaxEventStreams) {
        streams.fetch_sub(1);
        return send_error(res, 503, "events", "too many pages listening");
      }
      res.set_header("Cache-Control", "no-cache");
      res.set_header("X-Accel-Buffering", "no");
      auto seq = std::make_shared<std::uint64_t>(hub.last_seq());
      auto first = std::make_shared<bool>(true);
      res.set_chunked_content_provider(
          "text/event-stream",
          [this, seq, first](std::size_t, httplib::DataSink& sink) {
            const auto snapshot = [&] {
              std::lock_guard<std::mutex> lock(mutex);
              json j = state_json_locked();
              if (tail) j["live"] = tail->snapshot();
              *seq = hub.last_seq();
              return Event{*seq, "snapshot", j.dump()};
            };
            if (*first) {
              *first = false;
              const std::string m = "retry: 1000\n" + sse_message(snapshot());
              if (!sink.write(m.data(), m.size())) return false;
            }
            bool lost = false;
            const auto events = hub.wait_after(*seq, std::chrono::milliseconds(500), 256, &lost);
            if (hub.closed()) {
              sink.done();
              return true;
            }
            if (lost) {  // fell behind the log: start again from a snapshot
              const std::string m = sse_message(snapshot());
              return sink.write(m.data(), m.size());
            }
            std::string out;
            for (const Event& e : events) {
              out += sse_message(e);
              *seq = e.seq;
            }
            if (out.empty()) out = ": keep-alive\n\n";  // also finds a page that went away
            return sink.write(out.data(), out.size());
          },
          [this](bool) { streams.fetch_sub(1); });
    });
    http.Post("/api/run", [this](const httplib::Request& req, httplib::Response& res) {
      if (guard(req, res)) start_run(req, res);
    });
    http.Post("/api/stop", [this](const httplib::Request& req, httplib::Response& res) {
      if (guard(req, res)) stop_run(res);
    });
  }
};

ConsoleServer::ConsoleServer(ConsoleOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {
  Impl& m = *impl_;
  if (m.options.testbed_binary.empty()) {
    std::error_code ec;
    m.options.testbed_binary = fs::read_symlink("/proc/self/exe", ec);
  }
  m.token = m.options.token.empty() ? make_token() : m.options.token;
  m.static_dir = find_static_dir();
  if (m.static_dir.empty()) {
    throw std::runtime_error(
        "the console's page (index.html) is not installed: set TESTBED_CONSOLE_STATIC to its "
        "folder (console/static in the source tree)");
  }
  m.catalog = load_catalog(m.options.scenarios_dir);
  m.http.set_payload_max_length(kMaxBodyBytes);
  m.http.set_read_timeout(5, 0);
  m.http.set_write_timeout(5, 0);
  m.routes();
}

ConsoleServer::~ConsoleServer() {
  stop();
  if (impl_->poller.joinable()) impl_->poller.join();
}

int ConsoleServer::bind() {
  Impl& m = *impl_;
  if (!is_loopback_host(m.options.host) && !m.options.allow_remote) {
    throw std::runtime_error(
        fmt::format("--host {}: not a loopback address; serving the robot to the network needs "
                    "--allow-remote",
                    m.options.host));
  }
  if (!is_loopback_host(m.options.host)) {
    fmt::print(stderr,
               "warning: console on {}: anyone who can reach this address and has the token can "
               "move the robot\n",
               m.options.host);
  }
  std::error_code ec;
  fs::create_directories(m.options.runs_dir, ec);
  if (ec) {
    throw std::runtime_error(
        fmt::format("--runs {}: {}", m.options.runs_dir.string(), ec.message()));
  }
  m.port = m.options.port == 0
               ? m.http.bind_to_any_port(m.options.host)
               : (m.http.bind_to_port(m.options.host, m.options.port) ? m.options.port : -1);
  if (m.port <= 0) {
    throw std::runtime_error(
        fmt::format("cannot listen on {}:{} (in use?)", m.options.host, m.options.port));
  }
  m.poller = std::thread([&m] { m.poll_loop(); });
  return m.port;
}

void ConsoleServer::serve() { impl_->http.listen_after_bind(); }

void ConsoleServer::stop() {
  Impl& m = *impl_;
  if (m.shutting_down.exchange(true)) return;
  std::unique_ptr<ChildRun> child;
  {
    std::lock_guard<std::mutex> lock(m.mutex);
    child = std::move(m.child);
  }
  if (child && child->running()) {
    child->stop(std::chrono::milliseconds(static_cast<long>(m.options.stop_grace_s * 1e3)));
    child->wait_for(
        std::chrono::milliseconds(static_cast<long>(m.options.stop_grace_s * 1e3) + 2000));
  }
  child.reset();
  m.hub.close();
  m.http.stop();
  m.http.stop_connections();
}

const std::string& ConsoleServer::token() const { return impl_->token; }

std::string ConsoleServer::url() const {
  // Bound on every address (--allow-remote --host 0.0.0.0): the machine's name, the address an
  // operator elsewhere opens; 0.0.0.0 is not one.
  std::string host = impl_->options.host;
  if (host == "0.0.0.0" || host == "::" || host == "[::]") {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) == 0 && name[0] != '\0') host = name;
  }
  return fmt::format("http://{}:{}/?token={}", host, impl_->port, impl_->token);
}

int run_console(ConsoleOptions options) {
  // Ctrl-C and SIGTERM reach one thread (sigwait) that stops the server; the run's child gets
  // default handling (child_run.cc) and its own process group.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  ::signal(SIGPIPE, SIG_IGN);
  try {
    ConsoleServer server(std::move(options));
    server.bind();
    fmt::print("console {}\n", server.url());
    std::fflush(stdout);
    // Set by the signal thread, before it stops the server: the operator's Ctrl-C or a
    // supervisor's SIGTERM ends the console as it ends `testbed run`, with 130, once the run
    // it started has stopped (stop() waits for it).
    std::atomic<bool> serving{true}, interrupted{false};
    std::thread signals([&server, &serving, &interrupted, stop_signals] {
      int sig = 0;
      sigwait(&stop_signals, &sig);
      if (!serving.load()) return;  // the wake-up below
      interrupted = true;
      server.stop();
    });
    server.serve();
    // Served to the end without a signal (the accept loop failed): wake the signal thread.
    if (!interrupted.load()) {
      serving = false;
      ::kill(::getpid(), SIGTERM);
    }
    signals.join();
    return interrupted.load() ? 130 : 0;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: console: {}\n", e.what());
    return 2;
  }
}

}  // namespace testbed::console
