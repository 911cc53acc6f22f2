// metrics.json's writer: whole files by rename, and the reserved bytes in place when no copy
// can be written. A directory in the temporary's place makes the copy fail deterministically
// (EISDIR), as a full disk would, without a small file system.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "outputs/csv_writer.h"
#include "outputs/reserved_file.h"

namespace testbed::outputs {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

fs::path scratch(const std::string& name) {
  const fs::path d =
      fs::temp_directory_path() / ("reserved_file_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(ReservedFile, StartsPaddedToItsReserveAndIsReplacedWhole) {
  const fs::path d = scratch("whole");
  ReservedFile f(d / "m.json", "{\"a\": 1}\n", 4096);
  const std::string first = slurp(d / "m.json");
  EXPECT_EQ(first.size(), 4096u);
  EXPECT_EQ(first.rfind("{\"a\": 1}\n", 0), 0u);
  EXPECT_EQ(first.find_first_not_of(' ', 9), std::string::npos);
  EXPECT_EQ(f.replace("{\"b\": 2}\n", "{}\n"), "");
  EXPECT_EQ(slurp(d / "m.json"), "{\"b\": 2}\n");
  EXPECT_FALSE(fs::exists(d / "m.json.tmp"));
  fs::remove_all(d);
}

TEST(ReservedFile, WithNoRoomForACopyTheTextGoesIntoTheReservedBytes) {
  const fs::path d = scratch("in_place");
  ReservedFile f(d / "m.json", "{\"running\": true}\n", 64);
  fs::create_directories(d / "m.json.tmp");  // the copy cannot be written
  const std::string error = f.replace("{\"done\": 1}\n", "{}\n");
  EXPECT_NE(error.find("m.json: write failed: Is a directory (kept in the space reserved"),
            std::string::npos)
      << error;
  std::string kept = slurp(d / "m.json");
  EXPECT_EQ(kept.size(), 64u);
  EXPECT_EQ(kept.rfind("{\"done\": 1}\n", 0), 0u) << kept;
  // Too long for the reserve: the short form instead.
  const std::string long_text = "{\"x\": \"" + std::string(200, 'x') + "\"}\n";
  EXPECT_NE(f.replace(long_text, "{\"short\": 1}\n"), "");
  kept = slurp(d / "m.json");
  EXPECT_EQ(kept.rfind("{\"short\": 1}\n", 0), 0u) << kept;
  EXPECT_EQ(kept.size(), 64u);
  fs::remove_all(d);
}

TEST(CsvWriter, AFullDeviceIsAnErrorNamingTheFileAndTheSystemsReason) {
  try {
    CsvWriter w("/dev/full", {"t_s", "x_m"});
    FAIL() << "the header's write should have failed";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "/dev/full: write failed: No space left on device");
  }
}

}  // namespace
}  // namespace testbed::outputs
