// Splitting a CSV line: the lines the project writes (plain cells, empty cells, a non-finite
// number) and quoted cells as RFC 4180 writes them.
#include "outputs/csv_line.h"

#include <gtest/gtest.h>

namespace testbed::outputs {
namespace {

using Cells = std::vector<std::string>;

TEST(SplitCsvLine, PlainCellsAndEmptyOnes) {
  EXPECT_EQ(split_csv_line("t_s,force_N,nan"), (Cells{"t_s", "force_N", "nan"}));
  EXPECT_EQ(split_csv_line("1,,3"), (Cells{"1", "", "3"}));
  EXPECT_EQ(split_csv_line("1,2,"), (Cells{"1", "2", ""}));
  EXPECT_EQ(split_csv_line(""), (Cells{""}));
  EXPECT_EQ(split_csv_line(" a, b"), (Cells{" a", " b"}));  // not trimmed
}

TEST(SplitCsvLine, QuotedCellsHoldCommasAndDoubledQuotes) {
  EXPECT_EQ(split_csv_line("1,\"captures/a,b.png\",2"), (Cells{"1", "captures/a,b.png", "2"}));
  EXPECT_EQ(split_csv_line("\"say \"\"hi\"\"\",x"), (Cells{"say \"hi\"", "x"}));
}

}  // namespace
}  // namespace testbed::outputs
