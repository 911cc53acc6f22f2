// sbatch as a tied child: its job id read from --parsable's reply, its failure message passed
// on, a missing sbatch named, and one that hangs (a Slurm controller down) killed at the
// deadline with what it started, instead of `testbed sweep submit` waiting for minutes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "sweep/slurm_submit.h"

namespace testbed::sweep {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("testbed_slurm_submit_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path fake_sbatch(const fs::path& dir, const std::string& body) {
  const fs::path p = dir / "sbatch";
  std::ofstream(p) << "#!/bin/sh\n" << body;
  fs::permissions(p, fs::perms::owner_all);
  return p;
}

TEST(SlurmSubmit, TheJobIdIsWhatParsablePrintsBeforeTheCluster) {
  const fs::path dir = fresh("ok");
  const fs::path args = dir / "args";
  const fs::path sbatch =
      fake_sbatch(dir, "echo \"$@\" > '" + args.string() + "'\necho '4242;cluster_a'\n");
  const SubmitResult r = submit_batch_script(dir / "six.sbatch", 10.0, sbatch.string());
  ASSERT_TRUE(r.submitted) << r.error;
  EXPECT_EQ(r.job_id, "4242");
  std::string given;
  std::getline(std::ifstream(args), given);
  EXPECT_EQ(given, "--parsable " + (dir / "six.sbatch").string());
  fs::remove_all(dir);
}

TEST(SlurmSubmit, AFailureCarriesSbatchsOwnMessage) {
  const fs::path dir = fresh("fail");
  const fs::path sbatch =
      fake_sbatch(dir,
                  "echo 'sbatch: error: Batch job submission failed: Invalid partition name' >&2\n"
                  "exit 1\n");
  const SubmitResult r = submit_batch_script(dir / "six.sbatch", 10.0, sbatch.string());
  EXPECT_FALSE(r.submitted);
  EXPECT_EQ(r.error, "sbatch: error: Batch job submission failed: Invalid partition name");
  fs::remove_all(dir);
}

TEST(SlurmSubmit, ASbatchNotOnPathIsNamed) {
  const SubmitResult r = submit_batch_script("/tmp/x.sbatch", 10.0, "sbatch_not_installed_here");
  EXPECT_FALSE(r.submitted);
  EXPECT_EQ(r.error, "sbatch_not_installed_here is not on PATH (is Slurm installed?)");
}

TEST(SlurmSubmit, ASbatchThatHangsIsKilledAtTheDeadlineWithWhatItStarted) {
  const fs::path dir = fresh("hang");
  const fs::path helper_pid = dir / "helper.pid";
  const fs::path sbatch =
      fake_sbatch(dir, "sleep 60 &\necho $! > '" + helper_pid.string() + ".tmp'\nmv '" +
                           helper_pid.string() + ".tmp' '" + helper_pid.string() + "'\nwait\n");
  const auto start = std::chrono::steady_clock::now();
  const SubmitResult r = submit_batch_script(dir / "six.sbatch", 0.5, sbatch.string());
  const double took_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(r.submitted);
  EXPECT_THAT(r.error, HasSubstr("did not answer within 0.5 s"));
  EXPECT_LT(took_s, 30.0);  // not the helper's 60 s
  pid_t helper = 0;
  std::ifstream(helper_pid) >> helper;
  ASSERT_GT(helper, 0);
  // Gone: reaped, or a zombie until its reaper gets to it (bounded poll).
  bool gone = false;
  for (int i = 0; i < 250 && !gone; ++i) {
    std::ifstream stat("/proc/" + std::to_string(helper) + "/stat");
    std::string pid_field, comm, state;
    gone = !(stat >> pid_field >> comm >> state) || state == "Z";
    if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(gone) << "sbatch's helper " << helper << " outlived it";
  ::kill(helper, SIGKILL);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace testbed::sweep
