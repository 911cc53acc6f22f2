// `testbed console` as a process of its own, with a run started from its API: the run ends
// when the console is killed (SIGKILL: nothing of the console's runs; the parent-death signal
// does it) and when its terminal closes (SIGHUP: the console stops the run and exits). Every
// wait bounded; the console on a free loopback port.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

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

namespace testbed::console {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using std::chrono::seconds;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using process_watch::exit_of;

class ConsoleChildren : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    root_ =
        fs::temp_directory_path() / ("console_children_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "scenarios");
    // A 120 s hold on a real-time mock arm: alive until stopped, for as long as the test needs.
    std::ofstream(root_ / "scenarios" / "long_hold.yaml")
        << console_test::hold_yaml("long_hold", 120, 150, "delay_every_n: 3, delay_s: 0.04");
    std::vector<std::string> args = {TESTBED_BINARY, "console",
                                     "--port",       "0",
                                     "--scenarios",  (root_ / "scenarios").string(),
                                     "--runs",       (root_ / "runs").string()};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output().c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    if (posix_spawn(&console_, argv[0], &actions, nullptr, argv.data(), environ) != 0) {
      console_ = -1;
    }
    posix_spawn_file_actions_destroy(&actions);
  }
  void TearDown() override {
    if (console_ > 0) exit_of(console_, seconds(0));  // reaped, or killed if still there
    for (const pid_t p : runs_) {
      if (!process_watch::has_ended(p)) kill(p, SIGKILL);
    }
    fs::remove_all(root_);
  }
  fs::path output() const { return root_ / "console_output.txt"; }

  // The console's URL line ("console http://127.0.0.1:PORT/?token=T"): port and token.
  std::optional<std::pair<int, std::string>> wait_for_url(seconds timeout) {
    const std::regex url(R"(console http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]+))");
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      std::smatch m;
      const std::string text = read_text(output());
      if (std::regex_search(text, m, url)) return std::pair{std::stoi(m[1]), m[2].str()};
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return std::nullopt;
  }

  // Starts the long hold from the API; the run's process once it is holding.
  pid_t start_run() {
    const auto url = wait_for_url(seconds(60));
    if (!url) {
      ADD_FAILURE() << "no URL from the console: " << read_text(output());
      return -1;
    }
    httplib::Client client("127.0.0.1", url->first);
    client.set_connection_timeout(5, 0);
    client.set_read_timeout(30, 0);
    const auto r = client.Post("/api/run", {{"X-Testbed-Token", url->second}},
                               R"({"scenario": "long_hold"})", "application/json");
    if (!r || r->status != 202) {
      ADD_FAILURE() << "start refused: " << (r ? r->body : "no reply");
      return -1;
    }
    run_dir_ = root_ / "runs" / nlohmann::json::parse(r->body)["run"].get<std::string>();
    runs_ = process_watch::wait_for_children(console_, 1, seconds(30));
    if (runs_.size() != 1) {
      ADD_FAILURE() << runs_.size() << " runs under the console";
      return -1;
    }
    // Holding (its log written) before the console goes: a real run to orphan.
    const auto deadline = Clock::now() + seconds(60);
    while (!fs::exists(run_dir_ / "log.csv") && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return runs_.front();
  }

  // The run's outcome from its metrics.json, once written (bounded).
  std::string run_outcome() {
    const auto deadline = Clock::now() + seconds(20);
    while (!fs::exists(run_dir_ / "metrics.json") && Clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    std::ifstream in(run_dir_ / "metrics.json");
    const nlohmann::json m = nlohmann::json::parse(in, nullptr, false);
    return m.is_object() ? m["outcome"].value("status", "") : "";
  }

  fs::path root_, run_dir_;
  pid_t console_ = -1;
  std::vector<pid_t> runs_;
};

TEST_F(ConsoleChildren, TheRunEndsWhenTheConsoleIsKilled) {
  ASSERT_GT(console_, 0);
  const pid_t run = start_run();
  ASSERT_GT(run, 0);
  kill(console_, SIGKILL);
  EXPECT_EQ(exit_of(console_, seconds(10)), 128 + SIGKILL);
  const std::optional<double> ended_s = process_watch::wait_until_ended({run}, seconds(20));
  ASSERT_TRUE(ended_s) << "the run outlived the console";
  std::printf("the run ended %.2f s after the console's SIGKILL\n", *ended_s);
  // Its own safe stop (the parent-death signal is SIGHUP), log and outcome kept. The arm
  // stalls 40 ms every 3 states, so the run prints a note on the stalls at its end, to a
  // stderr whose reader (the console) is gone: it must not die of SIGPIPE there (it did, with
  // metrics.json left "running").
  ASSERT_TRUE(process_watch::has_ended(run));
  EXPECT_EQ(run_outcome(), "interrupted");
}

TEST_F(ConsoleChildren, TheRunEndsAndTheConsoleExitsWhenItsTerminalCloses) {
  ASSERT_GT(console_, 0);
  const pid_t run = start_run();
  ASSERT_GT(run, 0);
  kill(console_, SIGHUP);
  const std::optional<double> ended_s = process_watch::wait_until_ended({run}, seconds(20));
  ASSERT_TRUE(ended_s) << "the run outlived the console's SIGHUP";
  std::printf("the run ended %.2f s after the console's SIGHUP\n", *ended_s);
  // Ended as by Ctrl-C (130, run_console), after the run it started has stopped.
  EXPECT_EQ(exit_of(console_, seconds(30)), 130) << read_text(output());
  EXPECT_EQ(run_outcome(), "interrupted");
}

}  // namespace
}  // namespace testbed::console
