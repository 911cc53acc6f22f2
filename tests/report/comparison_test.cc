#include "report/comparison.h"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/report/markdown_rows.h"
#include "tests/report/plot_checks.h"
#include "tests/report/synthetic_run.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;
using testing::expect_valid_png;
using testing::expect_valid_svg;
using testing::read_file;
using testing::SyntheticRunOptions;
using testing::TempDir;
using testing::write_synthetic_run;

// The cells of the first Markdown table row that starts with `name`.
std::vector<std::string> md_row(const std::string& md, const std::string& name) {
  const auto rows = testing::md_rows(md, name);
  return rows.empty() ? std::vector<std::string>{} : rows.front();
}

std::vector<std::string> md_header(const std::string& md) {
  const size_t at = md.find("| run |");
  return md_row(md.substr(at), "run");
}

std::string cell(const std::vector<std::string>& header, const std::vector<std::string>& row,
                 const std::string& column) {
  for (size_t i = 0; i < header.size() && i < row.size(); ++i) {
    if (header[i] == column) return row[i];
  }
  return "<no column " + column + ">";
}

class ComparisonTest : public ::testing::Test {
 protected:
  void SetUp() override {
    write_synthetic_run(tmp_.path() / "runA",
                        {.scenario = "alpha", .rms_mm = 0.25, .with_lines = true});
    write_synthetic_run(tmp_.path() / "runB",
                        {.scenario = "beta", .rms_mm = 0.5, .perimeter_error_mm = 3.0});
    written_ = write_comparison({tmp_.path() / "runA", tmp_.path() / "runB"}, out());
  }
  fs::path out() const { return tmp_.path() / "cmp"; }

  TempDir tmp_;
  std::vector<fs::path> written_;
};

TEST_F(ComparisonTest, MarkdownTableHasBothRunsAndDashesForMissing) {
  const std::string md = read_file(out() / "comparison.md");
  const auto header = md_header(md);
  const auto a = md_row(md, "alpha (runA)");
  const auto b = md_row(md, "beta (runB)");
  ASSERT_FALSE(a.empty()) << md;
  ASSERT_FALSE(b.empty()) << md;
  // Markdown escapes '_' in the column names.
  EXPECT_EQ(cell(header, a, "outcome.status"), "completed");
  EXPECT_EQ(cell(header, a, "tracking.draw\\_tip\\_error\\_rms\\_mm"), "0.25");
  EXPECT_EQ(cell(header, b, "tracking.draw\\_tip\\_error\\_rms\\_mm"), "0.5");
  EXPECT_EQ(cell(header, a, "force.tool\\_force\\_mean\\_drawing\\_N"), "2.125");
  EXPECT_EQ(cell(header, a, "square.perimeter\\_error\\_mm"), "1.5");
  EXPECT_EQ(cell(header, b, "square.perimeter\\_error\\_mm"), "3");
  // "lines" is only in run A: a column, with "-" for run B.
  EXPECT_EQ(cell(header, a, "lines.straightness\\_max\\_mm"), "0.375");
  EXPECT_EQ(cell(header, b, "lines.straightness\\_max\\_mm"), "-");
  EXPECT_EQ(cell(header, b, "lines.count"), "-");
}

TEST_F(ComparisonTest, HtmlTableHasBothRunsAndDashesForMissing) {
  const std::string html = read_file(out() / "comparison.html");
  const size_t a = html.find("alpha (runA)");
  const size_t b = html.find("beta (runB)");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  const std::string row_a = html.substr(a, html.find("</tr>", a) - a);
  const std::string row_b = html.substr(b, html.find("</tr>", b) - b);
  EXPECT_NE(row_a.find(">0.25</td>"), std::string::npos) << row_a;
  EXPECT_NE(row_a.find(">0.375</td>"), std::string::npos) << row_a;
  EXPECT_NE(row_b.find(">0.5</td>"), std::string::npos) << row_b;
  EXPECT_NE(row_b.find("<td>-</td>"), std::string::npos) << row_b;
  EXPECT_NE(html.find("<th>lines.straightness_max_mm</th>"), std::string::npos);
  EXPECT_NE(html.find("src=\"comparison_error."), std::string::npos);
  EXPECT_NE(html.find("src=\"comparison_bars."), std::string::npos);
}

TEST_F(ComparisonTest, WritesValidPlots) {
  bool any_plot = false;
  for (const fs::path& file : written_) {
    ASSERT_TRUE(fs::exists(file)) << file;
    if (file.extension() == ".png") expect_valid_png(file);
    if (file.extension() == ".svg") expect_valid_svg(file);
    any_plot = any_plot || file.stem() == "comparison_error";
  }
  EXPECT_TRUE(any_plot);
  EXPECT_TRUE(fs::exists(out() / "comparison_error.png") ||
              fs::exists(out() / "comparison_error.svg"));
  EXPECT_TRUE(fs::exists(out() / "comparison_bars.png") ||
              fs::exists(out() / "comparison_bars.svg"));
}

TEST(Comparison, FolderWithoutMetricsIsAnErrorNamingThePath) {
  TempDir tmp;
  write_synthetic_run(tmp.path() / "good");
  fs::create_directories(tmp.path() / "empty");
  try {
    write_comparison({tmp.path() / "good", tmp.path() / "empty"}, tmp.path() / "cmp");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path() / "empty").string()), std::string::npos)
        << e.what();
  }
  // Nothing is written when an input is bad.
  EXPECT_FALSE(fs::exists(tmp.path() / "cmp" / "comparison.md"));
}

TEST(Comparison, MissingFolderIsAnErrorNamingThePath) {
  TempDir tmp;
  write_synthetic_run(tmp.path() / "good");
  try {
    write_comparison({tmp.path() / "good", tmp.path() / "gone"}, tmp.path() / "cmp");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((tmp.path() / "gone").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace testbed::report
