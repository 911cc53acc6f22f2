// `testbed console` as the operator starts it (the process, not the in-process server): its URL
// line, the page, the scratch scenarios, a run through the binary's own wiring, Ctrl-C; and
// --host beyond loopback, refused without --allow-remote and served with it. Loopback only,
// free ports chosen by the console (--port 0), every wait bounded.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/child_process/process_watch.h"
#include "tests/console/hold_scenario.h"

extern char** environ;

namespace testbed::console_command_test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::chrono::milliseconds;
using std::chrono::seconds;

std::string text_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class ConsoleCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ =
        fs::temp_directory_path() / ("console_command_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    // A half-second hold on mock devices (the arm streams in real time).
    std::ofstream(root_ / "scenarios" / "scratch_hold.yaml")
        << console_test::hold_yaml("scratch_hold", 0.5, 10);
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    fs::remove_all(root_);
  }

  void start(std::vector<std::string> extra) {
    std::vector<std::string> argv = {TESTBED_BINARY, "console",
                                     "--port",       "0",
                                     "--scenarios",  (root_ / "scenarios").string(),
                                     "--runs",       (root_ / "runs").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    const std::string log = (root_ / "console.log").string();
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, c[0], &actions, nullptr, c.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ASSERT_GT(pid_, 0);
  }

  // "console http://HOST:PORT/?token=TOKEN" within 20 s: sets port_ and token_.
  bool wait_for_url(const std::string& host) {
    const std::regex url("console http://" + std::regex_replace(host, std::regex("\\."), "\\.") +
                         R"(:(\d+)/\?token=([0-9a-f]+)\n)");
    for (int i = 0; i < 400; ++i) {
      std::smatch m;
      const std::string text = output();
      if (std::regex_search(text, m, url)) {
        port_ = std::stoi(m[1]);
        token_ = m[2];
        return true;
      }
      if (process_watch::has_ended(pid_)) return false;
      std::this_thread::sleep_for(milliseconds(50));
    }
    return false;
  }

  // The exit code (128 + signal) within `timeout`; -1 and SIGKILLed past it.
  int exit_code(milliseconds timeout) {
    const int code = process_watch::exit_of(pid_, timeout);
    pid_ = -1;
    return code;
  }

  std::string output() const { return text_of(root_ / "console.log"); }

  std::unique_ptr<httplib::Client> client() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", port_);
    c->set_connection_timeout(5, 0);
    c->set_read_timeout(10, 0);
    return c;
  }

  fs::path root_;
  pid_t pid_ = -1;
  int port_ = 0;
  std::string token_;
};

TEST_F(ConsoleCommandTest, ServesThePageTheScenariosAndARunThenCtrlCEndsItWith130) {
  start({});
  ASSERT_TRUE(wait_for_url("127.0.0.1")) << "no URL line: " << output();
  ASSERT_GT(port_, 0);
  EXPECT_EQ(token_.size(), 32u) << token_;  // 16 random bytes in hex
  auto c = client();

  // The page, as the printed URL opens it: the installed index.html byte for byte.
  auto page = c->Get("/?token=" + token_);
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type").rfind("text/html", 0), 0u);
  EXPECT_EQ(page->body, text_of(fs::path(TESTBED_SOURCE_DIR) / "console/static/index.html"));

  // The scratch folder's one scenario, as its file says.
  auto list = c->Get("/api/scenarios");
  ASSERT_TRUE(list);
  ASSERT_EQ(list->status, 200) << list->body;
  const json scenarios = json::parse(list->body);
  EXPECT_EQ(scenarios["scenarios_dir"], fs::absolute(root_ / "scenarios").string());
  ASSERT_EQ(scenarios["scenarios"].size(), 1u) << scenarios.dump();
  const json& s = scenarios["scenarios"][0];
  EXPECT_EQ(s["file"], "scratch_hold.yaml");
  EXPECT_EQ(s["name"], "scratch_hold");
  EXPECT_EQ(s["cell"], "ur5_draw");
  EXPECT_EQ(s["task"], "hold");
  EXPECT_NE(s["devices"].dump().find(R"({"backend":"mock_rt","device":"arm"})"), std::string::npos)
      << s["devices"].dump();

  // The robot's endpoints take the printed token and nothing else.
  auto no_token = c->Post("/api/stop", "", "application/json");
  ASSERT_TRUE(no_token);
  EXPECT_EQ(no_token->status, 403);
  auto wrong =
      c->Post("/api/stop", {{"X-Testbed-Token", std::string(32, '0')}}, "", "application/json");
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 403);
  auto idle_stop = c->Post("/api/stop", {{"X-Testbed-Token", token_}}, "", "application/json");
  ASSERT_TRUE(idle_stop);
  EXPECT_EQ(idle_stop->status, 409) << idle_stop->body;  // accepted, and nothing to stop

  // A run: the binary starts itself on the scratch scenario into --runs, and the status names
  // its devices as the backend registry describes them.
  auto run = c->Post("/api/run", {{"X-Testbed-Token", token_}}, R"({"scenario": "scratch_hold"})",
                     "application/json");
  ASSERT_TRUE(run);
  ASSERT_EQ(run->status, 202) << run->body;
  const fs::path run_dir = root_ / "runs" / json::parse(run->body)["run"].get<std::string>();
  json ended;
  for (int i = 0; i < 600 && ended.is_null(); ++i) {  // 30 s for a 0.5 s hold
    auto st = c->Get("/api/status");
    if (st && st->status == 200) {
      const json j = json::parse(st->body);
      if (j["state"] == "ended") ended = j;
    }
    if (ended.is_null()) std::this_thread::sleep_for(milliseconds(50));
  }
  ASSERT_FALSE(ended.is_null()) << "the run never ended: " << output();
  EXPECT_EQ(ended["run"]["exit_code"], 0) << ended.dump();
  bool described = false;
  for (const json& d : ended["devices"]) {
    if (d["device"] == "arm") {
      EXPECT_EQ(d["backend"], "mock_rt");
      EXPECT_EQ(d["about"]["known"], true) << d.dump();
      EXPECT_FALSE(d["about"]["summary"].get<std::string>().empty());
      described = true;
    }
  }
  EXPECT_TRUE(described) << ended.dump();
  const json metrics = json::parse(text_of(run_dir / "metrics.json"));
  EXPECT_EQ(metrics["scenario"], "scratch_hold");
  EXPECT_EQ(metrics["outcome"]["status"], "completed");

  // Ctrl-C: exit 130, and nothing listens on the port after.
  ::kill(pid_, SIGINT);
  EXPECT_EQ(exit_code(milliseconds(30000)), 130) << output();
  httplib::Client after("127.0.0.1", port_);
  after.set_connection_timeout(2, 0);
  EXPECT_FALSE(after.Get("/api/status"));
}

TEST_F(ConsoleCommandTest, ANonLoopbackHostIsRefusedWithoutAllowRemote) {
  start({"--host", "0.0.0.0"});
  EXPECT_EQ(exit_code(milliseconds(30000)), 2) << output();
  const std::string out = output();
  EXPECT_NE(out.find("--host 0.0.0.0: not a loopback address"), std::string::npos) << out;
  EXPECT_NE(out.find("--allow-remote"), std::string::npos) << out;
  // Refused before binding: no URL, and not even the runs folder, made just before the bind.
  EXPECT_EQ(out.find("console http://"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(root_ / "runs"));
}

TEST_F(ConsoleCommandTest, AllowRemoteWarnsAndServesOnEveryAddress) {
  start({"--host", "0.0.0.0", "--allow-remote"});
  // The URL names the machine, the address an operator elsewhere opens (0.0.0.0 is none).
  char hostname[256] = {};
  ASSERT_EQ(gethostname(hostname, sizeof hostname - 1), 0);
  ASSERT_TRUE(wait_for_url(hostname)) << "no URL line: " << output();
  EXPECT_NE(output().find("warning: console on 0.0.0.0: anyone who can reach this address and has "
                          "the token can move the robot\n"),
            std::string::npos)
      << output();
  // Bound on every address: loopback reaches it (the only one a test uses).
  auto c = client();
  auto status = c->Get("/api/status");
  ASSERT_TRUE(status);
  EXPECT_EQ(status->status, 200);
  EXPECT_EQ(json::parse(status->body)["state"], "idle");
  auto page = c->Get("/?token=" + token_);
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  auto stop = c->Post("/api/stop", {{"X-Testbed-Token", token_}}, "", "application/json");
  ASSERT_TRUE(stop);
  EXPECT_EQ(stop->status, 409) << stop->body;
  ::kill(pid_, SIGINT);
  EXPECT_EQ(exit_code(milliseconds(30000)), 130) << output();
}

}  // namespace
}  // namespace testbed::console_command_test
