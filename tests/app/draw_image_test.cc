// draw_image end to end: the UR5 in sim draws an image; the ink is measured against the image's
// skeleton (metrics.json) and, for a generated circle, against the circle itself.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>
#include <regex>
#include "media_io/image_file.h"

#include "tests/app/run_helpers.h"

namespace testbed::app_test {
namespace {

namespace fs = std::filesystem;

TEST(DrawImage, TheBundledImageIsDrawnWithinTheTargets) {
  const fs::path dir = out_dir("draw_image_bundled");
  const RunResult r =
      run_testbed("run " + scenario("ur5_draw_image.yaml") + " --no-render --out " + dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json m = read_json(dir / "metrics.json");
  const nlohmann::json& d = m["drawing"];
  EXPECT_LT(d["fidelity"]["chamfer_mean_mm"].get<double>(), 0.3);
  EXPECT_LT(d["fidelity"]["chamfer_p95_mm"].get<double>(), 1.0);
  EXPECT_GT(d["fidelity"]["skeleton_within_0_5mm_percent"].get<double>(), 99.0);
  EXPECT_LT(d["pen_up_mm"]["final"].get<double>(), d["pen_up_mm"]["greedy"].get<double>());
  EXPECT_LT(d["pen_up_mm"]["greedy"].get<double>(), d["pen_up_mm"]["input"].get<double>());
  EXPECT_LT(d["planning_s"].get<double>(), 1.0);
  // The run took the planned path's time, and the pen touched the paper at every pen-down.
  EXPECT_NEAR(d["drawing_time_s"].get<double>(), d["path_time_s"]["final"].get<double>(), 0.1);
  EXPECT_EQ(m["tracking"]["pen_downs_checked"].get<int>(), d["pen_down_chains"].get<int>());
  EXPECT_EQ(m["ink"]["strokes"].get<int>(), d["pen_down_chains"].get<int>());
  // strokes.svg: one path per stroke; image.png and paper.png beside it, and in the report.
  const std::string svg = read_file(dir / "strokes.svg");
  const std::regex path("<path ");
  EXPECT_EQ(
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), path), std::sregex_iterator()),
      d["strokes"].get<long>());
  EXPECT_TRUE(fs::exists(dir / "image.png"));
  EXPECT_TRUE(fs::exists(dir / "paper.png"));
  const std::string report = read_file(dir / "report.html");
  for (const char* f : {"image.png", "paper.png", "strokes.svg"}) {
    EXPECT_NE(report.find(std::string("src=\"") + f + "\""), std::string::npos) << f;
  }
}

// A circle of known radius, drawn by OpenCV: the ink must lie on the circle the image shows,
// scaled to the paper (paper frame: x = base y, y = 0.45 - base x for the model's sheet).
TEST(DrawImage, AnyImageFromTheCommandLineLandsWhereTheImageSaysOnThePaper) {
  const fs::path dir = out_dir("draw_image_circle");
  fs::create_directories(dir.parent_path());
  const fs::path png = fs::temp_directory_path() / "testbed_app_test_circle.png";
  cv::Mat img(300, 400, CV_8U, cv::Scalar(255));
  cv::circle(img, {200, 150}, 100, cv::Scalar(0), 6);
  ASSERT_TRUE(media_io::write_image(png.string(), img));
  const double width_m = 0.08, m_per_px = width_m / 400;
  const RunResult r = run_testbed("run " + scenario("ur5_draw_image.yaml") +
                                  " --no-render --set task.image.path=" + png.string() +
                                  " --set task.image.width_m=0.08 --set "
                                  "task.image.center_on_paper_m=[0.03,-0.02] --out " +
                                  dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The circle's centre on the paper: the image centre (199.5, 149.5) is at (0.03, -0.02).
  const double cx = 0.03 + (200 - 199.5) * m_per_px, cy = -0.02 - (150 - 149.5) * m_per_px;
  const double radius_m = 100 * m_per_px;
  std::istringstream ink(read_file(dir / "ink.csv"));
  std::string line;
  std::getline(ink, line);  // header: stroke,t_s,x_m,y_m,z_m,force_N
  double sum = 0.0, worst = 0.0;
  long n = 0;
  while (std::getline(ink, line)) {
    double v[6];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3],
                          &v[4], &v[5]),
              6);
    const double x_paper = v[3], y_paper = 0.45 - v[2];
    const double e = std::abs(std::hypot(x_paper - cx, y_paper - cy) - radius_m);
    sum += e;
    worst = std::max(worst, e);
    ++n;
  }
  ASSERT_GT(n, 400);
  EXPECT_LT(sum / n, 0.2e-3) << "mean distance of the ink from the circle";
  EXPECT_LT(worst, 0.6e-3);
  const nlohmann::json d = read_json(dir / "metrics.json")["drawing"];
  EXPECT_EQ(d["strokes"].get<int>(), 1);  // one closed stroke, one pen-down
}

// The header's size is checked before decoding, end to end: exit 2 naming the key, fast, where
// OpenCV's cv::Exception aborted `testbed validate` (exit 134).
TEST(DrawImage, AnImageOverThePixelLimitIsBadInput) {
  const fs::path png = fs::temp_directory_path() / "testbed_app_test_huge_header.png";
  const unsigned char huge_png[] = {0x89, 'P',  'N', 'G', '\r', '\n', 0x1a, '\n', 0,    0, 0,
                                    13,   'I',  'H', 'D', 'R',  0,    0,    0x4e, 0x20, 0, 0,
                                    0x4e, 0x20, 8,   0,   0,    0,    0,    0,    0,    0, 0};
  std::ofstream(png, std::ios::binary)
      .write(reinterpret_cast<const char*>(huge_png), sizeof huge_png);
  const RunResult r = run_testbed("validate " + scenario("ur5_draw_image.yaml") +
                                  " --set task.image.path=" + png.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("20000 x 20000 pixels (400.0 megapixels) is over the limit of 40.0 "
                          "megapixels (task.image.max_megapixels)"),
            std::string::npos)
      << r.output;
  fs::remove(png);
}

TEST(DrawImage, SameScenarioSameLogBitForBit) {
  const fs::path png = fs::temp_directory_path() / "testbed_app_test_det.png";
  cv::Mat img(200, 200, CV_8U, cv::Scalar(255));
  cv::line(img, {20, 20}, {180, 60}, cv::Scalar(0), 5);
  cv::line(img, {20, 180}, {180, 120}, cv::Scalar(0), 5);
  cv::circle(img, {100, 100}, 20, cv::Scalar(0), 5);
  ASSERT_TRUE(media_io::write_image(png.string(), img));
  std::string logs[2];
  for (int i = 0; i < 2; ++i) {
    const fs::path dir = out_dir("draw_image_det" + std::to_string(i));
    const RunResult r = run_testbed("run " + scenario("ur5_draw_image.yaml") +
                                    " --no-render --set task.image.width_m=0.05 --set "
                                    "task.image.path=" +
                                    png.string() + " --out " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    logs[i] = read_file(dir / "log.csv") + read_file(dir / "ink.csv");
  }
  EXPECT_GT(logs[0].size(), 10000u);
  EXPECT_TRUE(logs[0] == logs[1]);
}

void expect_bad_image(const std::string& sets, const std::string& message,
                      const std::string& name) {
  const fs::path dir = out_dir(name);
  const RunResult r = run_testbed("run " + scenario("ur5_draw_image.yaml") + " --no-render " +
                                  sets + " --out " + dir.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir)) << "a bad run must not leave outputs";
}

TEST(DrawImage, BadImagesAreRefusedBeforeAnythingMoves) {
  const std::string yaml = scenario("ur5_draw_image.yaml");
  expect_bad_image("--set task.image.path=nothing_here.png",
                   "task.image.path: image " +
                       (fs::path(yaml).parent_path() / "nothing_here.png").string() +
                       ": no such file",
                   "bad_image_missing");
  expect_bad_image("--set task.image.path=" + yaml, "is not a PNG, JPEG or BMP file name",
                   "bad_image_yaml");
  const fs::path white = fs::temp_directory_path() / "testbed_app_test_white.png";
  ASSERT_TRUE(media_io::write_image(white.string(), cv::Mat(50, 50, CV_8U, cv::Scalar(255))));
  expect_bad_image("--set task.image.path=" + white.string(),
                   "task.image.path: the image is one grey level (255: all white)",
                   "bad_image_white");
  const fs::path fake = fs::temp_directory_path() / "testbed_app_test_fake.png";
  std::ofstream(fake) << "not a png";
  expect_bad_image("--set task.image.path=" + fake.string(), "not a readable png image",
                   "bad_image_fake");
  // The scenario file's line is named for the key at fault.
  expect_bad_image("--set task.image.width_m=0.3", "task.image.width_m: the image (300 x 210 mm",
                   "bad_image_wide");
  expect_bad_image("--set task.image.center_on_paper_m=[0.1,0]", "leaves the 297 x 210 mm sheet",
                   "bad_image_off");
}

}  // namespace
}  // namespace testbed::app_test
