#include "report/text_escape.h"

#include <gtest/gtest.h>

namespace testbed::report {
namespace {

TEST(TextEscape, Html) {
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(html_escape("plain"), "plain");
}

TEST(TextEscape, UrlPathEncodesEachSegment) {
  EXPECT_EQ(url_path("plots/tip path#1.png"), "plots/tip%20path%231.png");
  EXPECT_EQ(url_path("../runs/r1/report.html"), "../runs/r1/report.html");
}

TEST(TextEscape, MarkdownKeepsCellsIntact) {
  EXPECT_EQ(markdown_escape("a|b"), "a\\|b");
  EXPECT_EQ(markdown_escape("x_y*z\nw"), "x\\_y\\*z w");
}

TEST(TextEscape, PlplotDoublesHash) { EXPECT_EQ(plplot_escape("run #3"), "run ##3"); }

}  // namespace
}  // namespace testbed::report
