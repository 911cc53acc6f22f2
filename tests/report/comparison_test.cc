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

// On the page a metric is a row, a run a column (it fits a 1280 px window however many
// metrics): alpha's value, then beta's, in each metric's row.
TEST_F(ComparisonTest, HtmlTableHasBothRunsAndDashesForMissing) {
  const std::string html = read_file(out() / "comparison.html");
  const size_t a = html.find("alpha (runA)");
  const size_t b = html.find("beta (runB)");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_LT(a, b);  // the header row names the runs in order
  const auto row = [&](const std::string& metric) {
    const size_t at = html.find("<tr><td>" + metric + "</td>");
    return at == std::string::npos ? std::string() : html.substr(at, html.find("</tr>", at) - at);
  };
  EXPECT_NE(row("tracking.draw_tip_error_rms_mm")
                .find("<td class=\"num\">0.25</td><td class=\"num\">0.5</td>"),
            std::string::npos)
      << html;
  // "lines" is only in run A: a row, with "-" for run B.
  EXPECT_NE(row("lines.straightness_max_mm").find("<td class=\"num\">0.375</td><td>-</td>"),
            std::string::npos)
      << html;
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
