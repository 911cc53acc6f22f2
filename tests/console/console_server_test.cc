// The console's endpoints over loopback: a real server on a free port, real child runs of the
// testbed binary, every wait bounded.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "console/console_server.h"
#include "console/csv_tail.h"
#include "tests/console/hold_scenario.h"

namespace testbed::console {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using console_test::hold_yaml;

class ConsoleServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() / ("console_test_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    std::ofstream(root_ / "scenarios" / "console_hold.yaml") << hold_yaml("console_hold", 40);
    std::ofstream(root_ / "scenarios" / "console_short_hold.yaml")
        << hold_yaml("console_short_hold", 0.5);
    fs::copy_file(fs::path(TESTBED_SOURCE_DIR) / "scenarios" / "fingerprint_program_2.yaml",
                  root_ / "scenarios" / "fingerprint_program_2.yaml");
    ConsoleOptions o;
    o.port = 0;
    o.scenarios_dir = root_ / "scenarios";
    o.runs_dir = root_ / "runs";
    o.testbed_binary = TESTBED_BINARY;
    o.stop_grace_s = 20.0;
    server_ = std::make_unique<ConsoleServer>(o);
    port_ = server_->bind();
    thread_ = std::thread([this] { server_->serve(); });
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
    client_->set_read_timeout(30, 0);
    client_->set_connection_timeout(5, 0);
  }
  void TearDown() override {
    server_->stop();
    if (thread_.joinable()) thread_.join();
    server_.reset();
    fs::remove_all(root_);
  }

  httplib::Result post(const std::string& path, const std::string& body, httplib::Headers headers) {
    return client_->Post(path.c_str(), headers, body, "application/json");
  }
  httplib::Headers with_token() const { return {{"X-Testbed-Token", server_->token()}}; }
  json status() {
    auto r = client_->Get("/api/status");
    return r && r->status == 200 ? json::parse(r->body) : json();
  }
  // Waits (bounded) for the run to end; its status.
  json wait_for_end(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    json s;
    while (std::chrono::steady_clock::now() < deadline) {
      s = status();
      if (s.value("state", "") == "ended") return s;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    return s;
  }
  std::size_t runs_made() const {
    std::size_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(root_ / "runs", ec)) n += e.is_directory();
    return n;
  }

  // Reads the event stream until `enough` says so or the timeout; returns every event as
  // (type, data).
  std::vector<std::pair<std::string, json>> read_events(
      std::chrono::seconds timeout,
      const std::function<bool(const std::vector<std::pair<std::string, json>>&)>& enough) {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(5, 0);
    std::vector<std::pair<std::string, json>> events;
    std::string buffer;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    c.Get("/api/events", [&](const char* data, size_t n) {
      buffer.append(data, n);
      for (std::size_t end; (end = buffer.find("\n\n")) != std::string::npos;) {
        const std::string message = buffer.substr(0, end);
        buffer.erase(0, end + 2);
        std::string type, payload;
        std::istringstream lines(message);
        for (std::string line; std::getline(lines, line);) {
          if (line.rfind("event: ", 0) == 0) type = line.substr(7);
          if (line.rfind("data: ", 0) == 0) payload = line.substr(6);
        }
        if (!type.empty()) events.emplace_back(type, json::parse(payload));
      }
      return !enough(events) && std::chrono::steady_clock::now() < deadline;
    });
    return events;
  }

  fs::path root_;
  std::unique_ptr<ConsoleServer> server_;
  int port_ = 0;
  std::thread thread_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(ConsoleServerTest, StatusIsIdleAndScenariosCarryTheirOperatorParameters) {
  const json s = status();
  EXPECT_EQ(s["state"], "idle");
  EXPECT_TRUE(s["run"].is_null());

  auto r = client_->Get("/api/scenarios");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const json list = json::parse(r->body)["scenarios"];
  ASSERT_EQ(list.size(), 3u);  // sorted by id
  const json& fp = list[2];
  EXPECT_EQ(fp["id"], "fingerprint_program_2");
  EXPECT_EQ(fp["cell"], "irb120_fingerprint");
  EXPECT_EQ(fp["task"], "fingerprint_program");
  // The file's numbers: force_N 5, safety.max_tool_force_N 20, repeat times 10, the default
  // bench's four sensors (scenario/fingerprint_program.h) tested in bench order.
  const json& force = fp["params"][0];
  EXPECT_EQ(force["name"], "force_N");
  EXPECT_DOUBLE_EQ(force["default"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(force["max"].get<double>(), 20.0);
  EXPECT_TRUE(force["max_exclusive"].get<bool>());
  const json& order = fp["params"][1];
  EXPECT_EQ(order["name"], "sensor_order");
  EXPECT_EQ(order["default"], json({"jig", "fpc_phone", "ome_phone", "ref_board"}));
  EXPECT_TRUE(order["editable"].get<bool>());
  const json& repeats = fp["params"][2];
  EXPECT_EQ(repeats["name"], "repeats");
  EXPECT_EQ(repeats["default"].get<int>(), 10);
  // The devices' backends, as the file sets them (here: all sim by default).
  bool saw_fingerprint = false;
  for (const json& d : fp["devices"]) {
    EXPECT_EQ(d["backend"], "sim");
    saw_fingerprint |= d["device"] == "fingerprint";
  }
  EXPECT_TRUE(saw_fingerprint);
  const json& hold = list[0];
  EXPECT_EQ(hold["id"], "console_hold");
  EXPECT_EQ(hold["devices"][0], json({{"device", "arm"}, {"backend", "mock_rt"}}));
  EXPECT_EQ(hold["devices"][1], json({{"device", "tool_force"}, {"backend", "mock"}}));
}

TEST_F(ConsoleServerTest, StartWithoutTokenOrFromAnotherOriginIsRefusedAndNothingStarts) {
  const std::string body = R"({"scenario": "console_short_hold"})";
  auto none = post("/api/run", body, {});
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 403);
  EXPECT_NE(none->body.find("token"), std::string::npos);
  auto wrong = post("/api/run", body, {{"X-Testbed-Token", std::string(32, '0')}});
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 403);
  // The right token from a page of another origin.
  httplib::Headers cross = with_token();
  cross.emplace("Origin", "http://evil.example");
  auto other = post("/api/run", body, cross);
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 403);
  EXPECT_NE(other->body.find("cross-origin"), std::string::npos);
  // A page whose name was rebound to 127.0.0.1 sends its own name as Host: refused, even reads.
  auto rebound = client_->Get("/api/status", {{"Host", "evil.example:" + std::to_string(port_)}});
  ASSERT_TRUE(rebound);
  EXPECT_EQ(rebound->status, 403);
  auto stop = post("/api/stop", "{}", {});
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 403);
  EXPECT_EQ(status()["state"], "idle");
  EXPECT_EQ(runs_made(), 0u);
}

// Issue 27, item 10: the page served for Host: localhost sends Origin: http://localhost:PORT;
// it is this console, so its Stop is answered (409: nothing runs), not refused as another page.
TEST_F(ConsoleServerTest, AStopFromThePageOpenedAsLocalhostIsThisConsolesOwn) {
  const std::string origin = "http://localhost:" + std::to_string(port_);
  httplib::Headers from_localhost = with_token();
  from_localhost.emplace("Origin", origin);
  auto stop = post("/api/stop", "{}", from_localhost);
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 409) << stop->body;
  EXPECT_EQ(json::parse(stop->body)["field"], "run");
  httplib::Headers named_localhost = from_localhost;
  named_localhost.emplace("Host", "localhost:" + std::to_string(port_));
  auto same = post("/api/stop", "{}", named_localhost);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->status, 409) << same->body;
  // Another port on localhost is another page.
  httplib::Headers other_port = with_token();
  other_port.emplace("Origin", "http://localhost:" + std::to_string(port_ + 1));
  auto other = post("/api/stop", "{}", other_port);
  ASSERT_TRUE(other);
  EXPECT_EQ(other->status, 403);
}

TEST_F(ConsoleServerTest, BadInputIsA4xxNamingTheFieldAndNothingStarts) {
  // 20 N is the scenario's safety.max_tool_force_N: the force must be below it.
  auto force =
      post("/api/run", R"({"scenario": "fingerprint_program_2", "params": {"force_N": 20}})",
           with_token());
  ASSERT_TRUE(force);
  EXPECT_EQ(force->status, 422);
  EXPECT_EQ(json::parse(force->body)["field"], "params.force_N");
  auto sensor = post(
      "/api/run", R"({"scenario": "fingerprint_program_2", "params": {"sensor_order": ["nope"]}})",
      with_token());
  ASSERT_TRUE(sensor);
  EXPECT_EQ(sensor->status, 422);
  EXPECT_EQ(json::parse(sensor->body)["field"], "params.sensor_order");
  auto unknown = post("/api/run", R"({"scenario": "no_such_scenario"})", with_token());
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_EQ(json::parse(unknown->body)["field"], "scenario");
  auto malformed = post("/api/run", R"({"scenario": )", with_token());
  ASSERT_TRUE(malformed);
  EXPECT_EQ(malformed->status, 400);
  EXPECT_EQ(json::parse(malformed->body)["field"], "body");
  EXPECT_EQ(status()["state"], "idle");
  EXPECT_EQ(runs_made(), 0u);
}

TEST_F(ConsoleServerTest, StreamsTheForceSamplesRefusesASecondStartAndStopEndsTheRunSafely) {
  auto start = post("/api/run", R"({"scenario": "console_hold"})", with_token());
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const std::string run = json::parse(start->body)["run"];
  auto second = post("/api/run", R"({"scenario": "console_short_hold"})", with_token());
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 409);
  EXPECT_NE(json::parse(second->body)["error"].get<std::string>().find(run), std::string::npos);

  // Force samples arrive while the arm holds: the mock sensor's 1.5 N, at rising times.
  std::vector<double> t_s, force_N;
  read_events(std::chrono::seconds(60), [&](const auto& events) {
    t_s.clear();
    force_N.clear();
    for (const auto& [type, data] : events) {
      if (type != "samples") continue;
      for (std::size_t i = 0; i < data["t"].size(); ++i) {
        t_s.push_back(double(data["t"][i]));
        force_N.push_back(double(data["f"][i]));
      }
    }
    return t_s.size() >= 20;
  });
  ASSERT_GE(t_s.size(), 20u);
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    EXPECT_DOUBLE_EQ(force_N[i], 1.5);
    if (i > 0) {
      EXPECT_GT(t_s[i], t_s[i - 1]);
    }
  }
  EXPECT_EQ(status()["light"], "green");

  auto stop = post("/api/stop", "{}", with_token());
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 202);
  const json end = wait_for_end(std::chrono::seconds(60));
  ASSERT_EQ(end["state"], "ended");
  EXPECT_EQ(end["run"]["exit_code"], 130);  // the run's own Ctrl-C path
  EXPECT_EQ(end["light"], "red");
  // The log is on disk, and every streamed sample is one of its rows (time and force).
  const fs::path log = root_ / "runs" / run / "log.csv";
  ASSERT_TRUE(fs::exists(log));
  CsvTail tail(log);
  const auto rows = tail.read_rows(64u << 20);
  const int t_col = tail.column("t_s"), f_col = tail.column("tool_force_N");
  ASSERT_GE(t_col, 0);
  ASSERT_GE(f_col, 0);
  std::size_t found = 0, k = 0;
  for (const auto& row : rows) {
    if (k < t_s.size() && csv_number(row[t_col]) == t_s[k]) {
      EXPECT_DOUBLE_EQ(csv_number(row[f_col]), force_N[k]);
      ++found;
      ++k;
    }
  }
  EXPECT_EQ(found, t_s.size());
  EXPECT_LT(csv_number(rows.back()[t_col]), 40.0);  // stopped well before the hold's end
}

TEST_F(ConsoleServerTest, AShortFingerprintProgramEndsWithItsCapturesAndItsReport) {
  // One press on the jig: the operator's sensor order and repeat count cut the program short.
  auto start = post("/api/run",
                    R"({"scenario": "fingerprint_program_2",
                        "params": {"force_N": 6, "sensor_order": ["jig"], "repeats": 1}})",
                    with_token());
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const json overrides = json::parse(start->body)["overrides"];
  ASSERT_EQ(overrides.size(), 2u);
  EXPECT_EQ(overrides[0], "task.fingerprint.force_N=6");
  // One sensor, one repeat of one press until capture.
  EXPECT_EQ(json::parse(start->body)["captures_planned"], 1);
  const auto events = read_events(std::chrono::seconds(240), [](const auto& ev) {
    for (const auto& [type, data] : ev) {
      if (type == "state" && data["state"] == "ended") return true;
    }
    return false;
  });
  std::vector<json> captures;
  std::size_t samples = 0;
  json ended;
  for (const auto& [type, data] : events) {
    if (type == "capture") captures.push_back(data);
    if (type == "samples") samples += data["t"].size();
    if (type == "state" && data["state"] == "ended") ended = data;
  }
  ASSERT_FALSE(ended.is_null());
  EXPECT_EQ(ended["run"]["exit_code"], 0) << ended.dump();
  EXPECT_GT(samples, 0u);
  ASSERT_EQ(captures.size(), 1u);
  EXPECT_EQ(captures[0]["sensor"], "jig");
  EXPECT_DOUBLE_EQ(captures[0]["force_ref_N"].get<double>(), 6.0);
  // Captured within the capture band (1 % of 6 N, the scenario's default) of the reference,
  // on the jig's window (z 0.156 m in the base frame, scenario/fingerprint_program.h).
  EXPECT_NEAR(captures[0]["force_N"].get<double>(), 6.0, 0.5);
  EXPECT_NEAR(captures[0]["pose"][2].get<double>(), 0.156, 0.01);
  // The image and the report are served from the run folder.
  auto image = client_->Get(captures[0]["url"].get<std::string>().c_str());
  ASSERT_TRUE(image);
  EXPECT_EQ(image->status, 200);
  EXPECT_EQ(image->body.substr(1, 3), "PNG");
  ASSERT_TRUE(ended["run"].contains("report_url"));
  auto report = client_->Get(ended["run"]["report_url"].get<std::string>().c_str());
  ASSERT_TRUE(report);
  EXPECT_EQ(report->status, 200);
  auto traversal = client_->Get("/runs/../scenarios/console_hold.yaml");
  ASSERT_TRUE(traversal);
  EXPECT_EQ(traversal->status, 404);
}

}  // namespace
}  // namespace testbed::console
