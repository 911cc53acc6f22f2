// The progress of validating a large sweep: silent while quick, a line per interval once slow.
#include "sweep/validation_progress.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

namespace testbed::sweep {
namespace {

std::string text_of(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[512];
  while (const size_t n = std::fread(buf, 1, sizeof buf, f)) s.append(buf, n);
  return s;
}

TEST(ValidationProgress, QuickValidationPrintsNothing) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    ValidationProgress p(12, out, std::chrono::seconds(1));
    for (int i = 1; i <= 12; ++i) p.checked(i);
    EXPECT_EQ(p.lines_printed(), 0);
  }
  EXPECT_EQ(text_of(out), "");
  std::fclose(out);
}

TEST(ValidationProgress, SlowValidationPrintsALinePerIntervalWithTheCountAndTimeLeft) {
  std::FILE* out = std::tmpfile();
  ASSERT_NE(out, nullptr);
  {
    ValidationProgress p(1000, out, std::chrono::milliseconds(200));
    p.checked(100);  // before the first interval: nothing yet
    EXPECT_EQ(p.lines_printed(), 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    p.checked(250);
    p.checked(251);  // within the next interval: nothing more
    EXPECT_EQ(p.lines_printed(), 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    p.checked(500);
    EXPECT_EQ(p.lines_printed(), 2);
    p.checked(1000);
  }
  const std::string text = text_of(out);
  std::fclose(out);
  EXPECT_NE(text.find("validating: 250 of 1000 runs checked (25.0 %), about "), std::string::npos)
      << text;
  EXPECT_NE(text.find("validating: 500 of 1000 runs checked (50.0 %), about "), std::string::npos)
      << text;
  EXPECT_NE(text.find("validating: 1000 of 1000 runs checked in "), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3) << text;
}

}  // namespace
}  // namespace testbed::sweep
