#include "report/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/report/synthetic_run.h"

namespace testbed::report {
namespace {

using testing::TempDir;
using testing::write_file;

TEST(CsvTable, ReadsColumnsByName) {
  TempDir dir;
  write_file(dir.path() / "a.csv", "t_s, x_m ,y_m\n0,1.5,-2\n0.5,2.5e-3,inf\n");
  const CsvTable table = CsvTable::read(dir.path() / "a.csv");
  EXPECT_EQ(table.rows(), 2u);
  ASSERT_EQ(table.columns().size(), 3u);
  EXPECT_EQ(table.columns()[1], "x_m");  // header cells are trimmed
  EXPECT_DOUBLE_EQ(table.column("x_m")[0], 1.5);
  EXPECT_DOUBLE_EQ(table.column("x_m")[1], 2.5e-3);
  EXPECT_DOUBLE_EQ(table.column("y_m")[0], -2);
  EXPECT_TRUE(std::isinf(table.column("y_m")[1]));
}

TEST(CsvTable, AbsentColumnsAreReportedNotFatal) {
  TempDir dir;
  write_file(dir.path() / "a.csv", "t_s,x_m\n0,1\n");
  const CsvTable table = CsvTable::read(dir.path() / "a.csv");
  EXPECT_FALSE(table.has("pos_error_mm"));
  EXPECT_EQ(table.find("pos_error_mm"), nullptr);
  EXPECT_THROW(table.column("pos_error_mm"), std::out_of_range);
}

TEST(CsvTable, BadAndMissingCellsReadAsNaN) {
  TempDir dir;
  write_file(dir.path() / "a.csv", "a,b,c\r\n1,oops,3\r\n4\r\n\r\n\"5\",\"6\",7\n");
  const CsvTable table = CsvTable::read(dir.path() / "a.csv");
  ASSERT_EQ(table.rows(), 3u);  // the blank line is skipped
  EXPECT_TRUE(std::isnan(table.column("b")[0]));
  EXPECT_DOUBLE_EQ(table.column("c")[0], 3);  // CRLF does not spoil the last cell
  EXPECT_TRUE(std::isnan(table.column("b")[1]));
  EXPECT_TRUE(std::isnan(table.column("c")[1]));
  EXPECT_DOUBLE_EQ(table.column("a")[2], 5);  // quoted numbers are numbers
  EXPECT_DOUBLE_EQ(table.column("b")[2], 6);
}

TEST(CsvTable, MissingFileNamesThePath) {
  TempDir dir;
  const auto file = dir.path() / "nope.csv";
  try {
    CsvTable::read(file);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
}

TEST(CsvTable, EmptyFileIsAnError) {
  TempDir dir;
  write_file(dir.path() / "empty.csv", "");
  EXPECT_THROW(CsvTable::read(dir.path() / "empty.csv"), std::runtime_error);
}

}  // namespace
}  // namespace testbed::report
