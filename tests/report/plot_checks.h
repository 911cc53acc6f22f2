#pragma once
// Checks that a plot file is a real image rather than an empty or truncated one.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include "media_io/image_file.h"

#include "tests/report/synthetic_run.h"

namespace testbed::report::testing {

inline void expect_valid_png(const std::filesystem::path& file) {
  SCOPED_TRACE(file.string());
  ASSERT_TRUE(std::filesystem::exists(file));
  const cv::Mat image = media_io::read_image(file.string());
  ASSERT_FALSE(image.empty());
  EXPECT_GE(image.cols, 400);
  EXPECT_GE(image.rows, 300);
  // Not a blank page: a plot has background plus axes, text and data in other colours.
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 5.0);
}

inline void expect_valid_svg(const std::filesystem::path& file) {
  SCOPED_TRACE(file.string());
  ASSERT_TRUE(std::filesystem::exists(file));
  const std::string text = read_file(file);
  EXPECT_TRUE(text.rfind("<?xml", 0) == 0 || text.find("<svg") != std::string::npos);
  EXPECT_GT(text.size(), 1000u);
}

}  // namespace testbed::report::testing
