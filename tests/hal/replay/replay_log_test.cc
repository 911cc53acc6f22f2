// The replay backend's log reader: a log.csv as the loop writes it reads back to its numbers;
// every damaged file is an error naming the file and the line at fault.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "hal/replay/replay_columns.h"
#include "hal/replay/replay_log.h"

namespace testbed::hal::replay {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::string& text) {
  try {
    ReplayLog::parse(text, "run/log.csv");
  } catch (const ReplayLogError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReplayLog, ReadsTheNumbersAsPrinted) {
  const ReplayLog log = ReplayLog::parse(
      "t_s,phase,q_a_rad,plate_force_N\n0.008,0,2.8965934583695856,nan\n"
      "0.016000000000000007,1,-9.098765542273367e-07,2.5\n",
      "log.csv");
  ASSERT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.columns().size(), 4u);
  EXPECT_EQ(log.t_s(1), 0.016000000000000007);  // bit for bit: fmt prints round-trip decimals
  EXPECT_EQ(log.at(0, 2), 2.8965934583695856);
  EXPECT_TRUE(std::isnan(log.at(0, 3)));
  EXPECT_EQ(log.column("plate_force_N"), 3u);
  EXPECT_EQ(log.column("missing"), std::nullopt);
}

TEST(ReplayLog, WindowsLineEndsAreRead) {
  const ReplayLog log = ReplayLog::parse("t_s,x\r\n1,2\r\n2,3\r\n", "log.csv");
  ASSERT_EQ(log.rows(), 2u);
  EXPECT_EQ(log.at(1, 1), 3.0);
}

// A log read while its run still writes it (or after a crash) may end inside a number: 3.14159
// cut to 3.1 parses, so a last row without its line end is refused, not read short.
TEST(ReplayLog, ALastRowWithoutItsLineEndIsACutOffRow) {
  EXPECT_THROW(ReplayLog::parse("t_s,x\n1,2\n2,3.1", "log.csv"), ReplayLogError);
  try {
    ReplayLog::parse("t_s,x\n1,2\n2,3.1", "run/log.csv");
  } catch (const ReplayLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr("run/log.csv:3: the last row has no line end"));
  }
}

TEST(ReplayLog, EveryDamageNamesTheFileAndLine) {
  EXPECT_EQ(error_of(""),
            "run/log.csv:1: no header: a log.csv starts with its column names (t_s,...)");
  EXPECT_EQ(error_of("t_s,x\n"), "run/log.csv:2: no rows: the recording holds no control cycle");
  EXPECT_EQ(error_of("x,y\n1,2\n"),
            "run/log.csv:1: no t_s column: the replay needs each row's time");
  EXPECT_EQ(error_of("t_s,x,x\n1,2,3\n"), "run/log.csv:1: column x appears twice");
  EXPECT_EQ(error_of("t_s,,x\n1,2,3\n"), "run/log.csv:1: column 2 has an empty name");
  EXPECT_THAT(error_of("t_s,a b\n1,2\n"), HasSubstr("run/log.csv:1: column name 'a b'"));
  EXPECT_EQ(error_of("t_s,x\n1,2\n2,3,4\n"),
            "run/log.csv:3: more fields than the header's 2 columns");
  EXPECT_EQ(error_of("t_s,x\n1,2\n2\n"),
            "run/log.csv:3: 1 fields, the header has 2 columns (a cut-off row?)");
  EXPECT_EQ(error_of("t_s,x\n1,2\n2,\n"), "run/log.csv:3: column x: '' is not a number");
  EXPECT_EQ(error_of("t_s,x\n1, 2\n"), "run/log.csv:2: column x: ' 2' is not a number");
  EXPECT_EQ(error_of("t_s,x\n1,0x10\n"), "run/log.csv:2: column x: '0x10' is not a number");
  EXPECT_EQ(error_of("t_s,x\n1,2\n\n2,3\n"), "run/log.csv:3: empty line");
  EXPECT_EQ(error_of("t_s,x\nnan,2\n"), "run/log.csv:2: t_s is nan");
  EXPECT_EQ(error_of("t_s,x\n1,2\n0.5,3\n"),
            "run/log.csv:3: t_s = 0.5 s does not come after the row before's 1 s");
  EXPECT_EQ(error_of("t_s,x\n1,2\n1,3\n"),
            "run/log.csv:3: t_s = 1 s does not come after the row before's 1 s");
}

TEST(ReplayLog, AColumnTheReplayReadsMustHoldNumbers) {
  const ReplayLog log = ReplayLog::parse("t_s,f\n1,2\n2,nan\n", "log.csv");
  try {
    log.require_finite(1);
    FAIL() << "a NaN passed";
  } catch (const ReplayLogError& e) {
    EXPECT_STREQ(e.what(), "log.csv:3: column f is nan: the replay needs a number there");
  }
}

TEST(ReplayLog, AFileThatIsNotThereSaysSo) {
  try {
    ReplayLog::read("/nonexistent/log.csv");
    FAIL();
  } catch (const ReplayLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/log.csv: cannot read"));
  }
}

TEST(ReplayLog, TheHeaderAloneIsReadWithoutTheRows) {
  const auto file = std::filesystem::temp_directory_path() / "testbed_replay_header_test.csv";
  std::ofstream(file) << "t_s,q_a_rad,plate_force_N\n1,2,3\n1,not a row\n";
  const ReplayLog header = ReplayLog::read_header(file);
  EXPECT_EQ(header.columns(), (std::vector<std::string>{"t_s", "q_a_rad", "plate_force_N"}));
  EXPECT_EQ(header.rows(), 0u);
  std::ofstream(file) << "t_s,t_s\n";
  EXPECT_THROW(ReplayLog::read_header(file), ReplayLogError);
}

TEST(ReplayColumns, TheArmNeedsEveryJointAndAllOrNoneOfAGroup) {
  const std::vector<std::string> joints{"a", "b"};
  const ReplayLog full =
      ReplayLog::parse("t_s,q_a_rad,q_b_rad,qd_a_rad_s,qd_b_rad_s\n1,0,0,0,0\n", "f");
  const ArmColumns c = bind_arm_columns(full, joints, true);
  EXPECT_EQ(c.q_rad, (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(c.qd_rad_s, (std::vector<std::size_t>{3, 4}));
  EXPECT_FALSE(c.X_base_tool0);  // from the kinematics
  const auto error = [&](const std::string& text, bool fk) {
    try {
      bind_arm_columns(ReplayLog::parse(text, "f"), joints, fk);
    } catch (const ReplayLogError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error("t_s,q_a_rad\n1,0\n", true), HasSubstr("f: no column q_b_rad"));
  EXPECT_EQ(error("t_s,q_a_rad,q_b_rad,qd_a_rad_s\n1,0,0,0\n", true),
            "f: has some of the joint velocity columns but not qd_b_rad_s");
  EXPECT_EQ(error("t_s,q_a_rad,q_b_rad\n1,0,0\n", false),
            "f: no flange pose (tool0_x_m ...) and no kinematics to compute it");
  EXPECT_EQ(error("t_s,q_a_rad,q_b_rad\n1,0,nan\n", true),
            "f:2: column q_b_rad is nan: the replay needs a number there");
}

// The limits that keep a hostile or damaged file from costing unbounded memory or time.
TEST(ReplayLog, ItsLimitsAreErrorsNamingTheFile) {
  std::string header = "t_s";
  for (std::size_t i = 1; i <= ReplayLog::kMaxColumns; ++i) header += ",c" + std::to_string(i);
  EXPECT_EQ(error_of(header + "\n"),
            "run/log.csv:1: more than " + std::to_string(ReplayLog::kMaxColumns) + " columns");
  EXPECT_EQ(error_of("t_s," + std::string(257, 'x') + "\n1,2\n"),
            "run/log.csv:1: column 2 has too long a name");
  EXPECT_EQ(error_of("t_s," + std::string(256, 'x') + "\n1,2\n"), "no error");

  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("testbed_replay_limits_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  // A header with no line end, longer than any header can be: read_header stops reading.
  const std::filesystem::path endless = dir / "endless.csv";
  std::ofstream(endless) << std::string(ReplayLog::kMaxColumns * 300, 'a');
  try {
    ReplayLog::read_header(endless);
    ADD_FAILURE() << "an endless header was read";
  } catch (const ReplayLogError& e) {
    EXPECT_EQ(std::string(e.what()), endless.string() + ":1: the header is longer than any log's");
  }
  // A folder given as the log.
  try {
    ReplayLog::read(dir);
    ADD_FAILURE() << "a folder was read as a log";
  } catch (const ReplayLogError& e) {
    EXPECT_THAT(e.what(), HasSubstr(dir.string() + ": cannot read"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace testbed::hal::replay
