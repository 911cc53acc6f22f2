// spawn_tied_child: the child dies with its parent's forking thread, whatever the parent's
// signal mask; it has its own process group; an executable that cannot start is an error.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <system_error>
#include <thread>

#include "child_process/tied_child.h"
#include "tests/child_process/process_watch.h"

namespace testbed::child_process {
namespace {

using std::chrono::seconds;

TiedChildSpec spec_of(std::vector<std::string> argv, std::string stdout_file = "") {
  TiedChildSpec spec;
  spec.argv = std::move(argv);
  spec.stdout_file = std::move(stdout_file);
  return spec;
}

// Waits up to `timeout` for our child `pid`; its status, or -1 (the child SIGKILLed) past that.
int reap(pid_t pid, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

TEST(TiedChild, DiesWhenItsParentIsKilled) {
  // A middle process starts a tied `sleep 60`, reports its pid and is SIGKILLed: no cleanup
  // of its own runs, only the parent-death signal can end the sleep.
  int report[2];
  ASSERT_EQ(pipe(report), 0);
  const pid_t middle = fork();
  ASSERT_GE(middle, 0);
  if (middle == 0) {
    close(report[0]);
    pid_t sleeper = -1;
    try {
      sleeper = spawn_tied_child(spec_of({"/bin/sleep", "60"}));
    } catch (...) {
      _exit(1);
    }
    [[maybe_unused]] const ssize_t n = write(report[1], &sleeper, sizeof sleeper);
    pause();  // until the test's SIGKILL
    _exit(0);
  }
  close(report[1]);
  pid_t sleeper = -1;
  ASSERT_EQ(read(report[0], &sleeper, sizeof sleeper), static_cast<ssize_t>(sizeof sleeper));
  close(report[0]);
  ASSERT_GT(sleeper, 0);
  ASSERT_FALSE(process_watch::has_ended(sleeper));
  kill(middle, SIGKILL);
  EXPECT_EQ(reap(middle, seconds(10)), SIGKILL);  // a raw status: killed by SIGKILL
  const std::optional<double> ended_s =
      process_watch::wait_until_ended({sleeper}, std::chrono::seconds(10));
  if (!ended_s) kill(sleeper, SIGKILL);  // not left behind by a failure
  ASSERT_TRUE(ended_s) << "the sleep outlived its parent";
  std::printf("tied sleep ended %.3f s after its parent's SIGKILL\n", *ended_s);
}

TEST(TiedChild, HasItsOwnGroupAndDefaultSignalsWhateverTheParentBlocks) {
  // The console blocks SIGINT and SIGTERM in every thread (one thread sigwaits for them) and
  // ignores SIGPIPE: its child must not inherit either, or a stop request would never land.
  sigset_t blocked, old;
  sigemptyset(&blocked);
  sigaddset(&blocked, SIGINT);
  sigaddset(&blocked, SIGTERM);
  ASSERT_EQ(pthread_sigmask(SIG_BLOCK, &blocked, &old), 0);
  struct sigaction ignore {
  }, old_int{};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGINT, &ignore, &old_int);
  const pid_t pid = spawn_tied_child(spec_of({"/bin/sleep", "60"}));
  sigaction(SIGINT, &old_int, nullptr);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  EXPECT_EQ(getpgid(pid), pid);
  EXPECT_NE(getpgid(pid), getpgrp());
  signal_child_group(pid, SIGINT);
  const int status = reap(pid, seconds(10));
  ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
}

TEST(TiedChild, StdoutGoesToItsFileAndStdinIsEmpty) {
  const std::string out = ::testing::TempDir() + "tied_child_out_" + std::to_string(getpid());
  // `cat` copies stdin to stdout: /dev/null gives nothing, so only the echo's line is there.
  const pid_t pid = spawn_tied_child(
      spec_of({"/bin/sh", "-c", "echo started; cat; echo $(($$ == $(ps -o pgid= $$)))"}, out));
  const int status = reap(pid, seconds(10));
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  std::FILE* f = std::fopen(out.c_str(), "r");
  ASSERT_NE(f, nullptr);
  char text[64] = {};
  const size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  std::remove(out.c_str());
  EXPECT_EQ(std::string(text, n), "started\n1\n");
}

TEST(TiedChild, AnExecutableThatCannotStartIsAnErrorNamingIt) {
  try {
    spawn_tied_child(spec_of({"/nonexistent/testbed"}));
    FAIL() << "no error";
  } catch (const std::system_error& e) {
    EXPECT_EQ(e.code().value(), ENOENT);
    EXPECT_NE(std::string(e.what()).find("/nonexistent/testbed"), std::string::npos) << e.what();
  }
  // Reaped before the throw: no child of ours is left.
  EXPECT_EQ(waitpid(-1, nullptr, WNOHANG), -1);
  EXPECT_EQ(errno, ECHILD);
}

}  // namespace
}  // namespace testbed::child_process
