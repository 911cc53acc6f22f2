// The `command` fingerprint sensor runs a vendor's capture tool as a child tied to the run: found
// on PATH like a shell finds it, its image read back, and a tool that hangs killed at the
// timeout together with whatever it started (a vendor's helper daemon must not outlive the run).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <thread>

#include "hal/command/command_fingerprint_sensor.h"

namespace testbed::hal::command {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("testbed_command_sensor_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path write_tool(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path tool = dir / name;
  std::ofstream(tool) << "#!/bin/sh\n" << body;
  fs::permissions(tool, fs::perms::owner_all);
  return tool;
}

std::unique_ptr<CommandFingerprintSensor> active_sensor(const std::string& program,
                                                        const fs::path& dir, double timeout_s) {
  CommandFingerprintConfig c;
  c.program = program;
  c.timeout_s = timeout_s;
  c.sensor_ids = {"jig"};
  c.work_dir = dir.string();
  auto s = std::make_unique<CommandFingerprintSensor>("fingerprint", c);
  EXPECT_TRUE(s->configure());
  EXPECT_TRUE(s->activate());
  return s;
}

// A process is gone once it is reaped or a zombie (its reaper may take a moment): polled, bounded.
bool gone_within(pid_t pid, std::chrono::seconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string pid_field, comm, state;
    if (!(stat >> pid_field >> comm >> state) || state == "Z") return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

TEST(CommandFingerprintSensor, FindsTheToolOnPathAndReadsItsImage) {
  const fs::path dir = work_dir("path");
  // $4 is the --out file: a 4x2 image, pixels 1..8.
  write_tool(dir, "vendor_capture",
             "printf 'P5\\n4 2\\n255\\n' > \"$4\"\n"
             "printf '\\001\\002\\003\\004\\005\\006\\007\\010' >> \"$4\"\n");
  const std::string old_path = std::getenv("PATH") ? std::getenv("PATH") : "";
  ::setenv("PATH", (dir.string() + ":" + old_path).c_str(), 1);
  const auto s = active_sensor("vendor_capture", dir, 5.0);
  FingerprintImage image;
  const Result r = s->capture("jig", image);
  ::setenv("PATH", old_path.c_str(), 1);
  ASSERT_TRUE(r) << r.message;
  EXPECT_EQ(image.width_px, 4);
  EXPECT_EQ(image.height_px, 2);
  ASSERT_EQ(image.grey.size(), 8u);
  EXPECT_EQ(image.grey[0], 1);
  EXPECT_EQ(image.grey[7], 8);
}

TEST(CommandFingerprintSensor, AToolNotFoundIsACaptureErrorNamingIt) {
  const fs::path dir = work_dir("missing");
  const auto s = active_sensor("no_such_capture_tool_here", dir, 1.0);
  FingerprintImage image;
  const Result r = s->capture("jig", image);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("cannot run 'no_such_capture_tool_here --sensor jig --out"));
  EXPECT_THAT(r.message, HasSubstr("No such file or directory"));
}

TEST(CommandFingerprintSensor, AHangingToolIsKilledAtTheTimeoutWithWhatItStarted) {
  const fs::path dir = work_dir("hang");
  const fs::path helper_pid_file = dir / "helper.pid";
  // The tool starts a helper (a vendor's daemon) and hangs on it.
  const fs::path tool =
      write_tool(dir, "hanging_capture",
                 "sleep 60 &\necho $! > '" + helper_pid_file.string() + ".tmp'\nmv '" +
                     helper_pid_file.string() + ".tmp' '" + helper_pid_file.string() + "'\nwait\n");
  const auto s = active_sensor(tool.string(), dir, 0.5);
  FingerprintImage image;
  const Result r = s->capture("jig", image);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.message, HasSubstr("did not finish within 0.5 s"));
  ASSERT_TRUE(fs::exists(helper_pid_file));
  pid_t helper = 0;
  std::ifstream(helper_pid_file) >> helper;
  ASSERT_GT(helper, 0);
  EXPECT_TRUE(gone_within(helper, std::chrono::seconds(5)))
      << "the helper " << helper << " outlived its tool";
  ::kill(helper, SIGKILL);  // in case it did not die: no orphan left by the test
}

}  // namespace
}  // namespace testbed::hal::command
