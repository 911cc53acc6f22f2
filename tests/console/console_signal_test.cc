// `testbed console` as the operator runs it (issue 27, item 10): Ctrl-C or SIGTERM stops the
// run it started and ends the console with 130, as they end `testbed run`. A real process on a
// free loopback port; every wait bounded.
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

#include "tests/console/hold_scenario.h"

extern char** environ;

namespace testbed::console {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ConsoleProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ = fs::temp_directory_path() / ("console_signal_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    // A hold on mock devices (the arm streams in real time): it lasts until it is stopped.
    std::ofstream(root_ / "scenarios" / "console_hold.yaml")
        << console_test::hold_yaml("console_hold", 40);
    start_console();
  }
  void TearDown() override {
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    fs::remove_all(root_);
  }

  void start_console() {
    const std::string log = (root_ / "console.log").string();
    std::vector<std::string> argv = {TESTBED_BINARY, "console",
                                     "--port",       "0",
                                     "--scenarios",  (root_ / "scenarios").string(),
                                     "--runs",       (root_ / "runs").string()};
    std::vector<char*> c;
    for (auto& a : argv) c.push_back(a.data());
    c.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    if (posix_spawn(&pid_, c[0], &actions, nullptr, c.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    ASSERT_GT(pid_, 0);
    // "console http://127.0.0.1:PORT/?token=TOKEN", within 20 s.
    const std::regex url(R"(console http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]+))");
    for (int i = 0; i < 400; ++i) {
      std::smatch m;
      const std::string text = output();
      if (std::regex_search(text, m, url)) {
        port_ = std::stoi(m[1]);
        token_ = m[2];
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    FAIL() << "the console printed no URL: " << output();
  }

  std::string output() const {
    std::ifstream in(root_ / "console.log");
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // The console's exit status within `timeout`; nothing when it is still running.
  std::optional<int> wait_exit(std::chrono::seconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return std::nullopt;
  }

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

TEST_F(ConsoleProcessTest, CtrlCEndsAnIdleConsoleWith130) {
  ASSERT_GT(port_, 0);
  auto status = client()->Get("/api/status");
  ASSERT_TRUE(status);
  EXPECT_EQ(status->status, 200);
  ::kill(pid_, SIGINT);
  const auto code = wait_exit(std::chrono::seconds(30));
  ASSERT_TRUE(code) << "the console did not end on SIGINT";
  EXPECT_EQ(*code, 130) << output();
}

TEST_F(ConsoleProcessTest, SigtermStopsTheRunningRunThenEndsTheConsoleWith130) {
  ASSERT_GT(port_, 0);
  auto c = client();
  auto start = c->Post("/api/run", {{"X-Testbed-Token", token_}}, R"({"scenario": "console_hold"})",
                       "application/json");
  ASSERT_TRUE(start);
  ASSERT_EQ(start->status, 202) << start->body;
  const fs::path run_dir = root_ / "runs" / json::parse(start->body)["run"].get<std::string>();
  // Running: its log has rows (the header and more) before the signal.
  bool logging = false;
  for (int i = 0; i < 600 && !logging; ++i) {
    std::ifstream log(run_dir / "log.csv");
    std::string header, row;
    logging = std::getline(log, header) && std::getline(log, row);
    if (!logging) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(logging) << "the run never logged";

  ::kill(pid_, SIGTERM);
  const auto code = wait_exit(std::chrono::seconds(60));
  ASSERT_TRUE(code) << "the console did not end on SIGTERM";
  EXPECT_EQ(*code, 130) << output();
  // The run was stopped the way Ctrl-C stops it (its own exit 130: metrics written) before the
  // console ended, not left behind.
  std::ifstream metrics(run_dir / "metrics.json");
  ASSERT_TRUE(metrics) << "the run's metrics.json is missing";
  const json m = json::parse(metrics);
  EXPECT_EQ(m["outcome"]["status"], "interrupted") << m.dump();
}

}  // namespace
}  // namespace testbed::console
