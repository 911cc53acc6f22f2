#include "report/identification_plots.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "sysid/experiment.h"
#include "tests/report/plot_checks.h"
#include "tests/report/synthetic_run.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;
using testing::expect_valid_png;
using testing::expect_valid_svg;
using testing::read_file;
using testing::TempDir;

constexpr double kTs = 0.02;

// The thesis's force-loop model (eq. 4.1) with coloured noise, C = 1 - 0.7 z^-1, driven by
// random +-1 steps: ARX [3 2 0 2] and ARMAX [3 2 1 2] are then the families' answers.
sysid::IoData force_loop_record() {
  Eigen::VectorXd a(4), b(2), c(2);
  a << 1.0, -1.295, 0.003601, 0.2912;
  b << 0.09522, 0.04814;
  c << 1.0, -0.7;
  const sysid::PolynomialModel truth(a, b, c, /*nk=*/2, kTs);
  const Eigen::VectorXd u = sysid::RandomStepReference({-1.0, 1.0, 1, 10, 5}).generate(3000);
  return sysid::simulate_with_white_noise(truth, u, 1e-3, 6);
}

// A grid around the true orders keeps the test to milliseconds; the full grid is
// tests/sysid's job.
sysid::IdentificationOptions narrow_options() {
  sysid::IdentificationOptions options;
  options.search.na_min = options.search.na_max = 3;
  options.search.nb_min = options.search.nb_max = 2;
  options.search.nk_min = 1;
  options.search.nk_max = 2;
  options.search.nc_max = 1;
  return options;
}

class IdentificationOutputs : public ::testing::Test {
 protected:
  void SetUp() override {
    data_ = force_loop_record();
    report_ = sysid::identify_force_loop(data_.u, data_.y, kTs, narrow_options());
  }
  sysid::IoData data_;
  sysid::IdentificationReport report_;
};

TEST_F(IdentificationOutputs, WritesTheJsonTheSummaryAndBothPlots) {
  TempDir tmp;
  const fs::path out = tmp.path() / "identification";
  const std::vector<fs::path> files =
      write_identification_outputs(report_, data_.u, data_.y, kTs, out);
  std::set<std::string> names;
  for (const fs::path& file : files) {
    EXPECT_TRUE(fs::exists(file)) << file;
    names.insert(file.filename().string());
  }
  for (const char* name : {"identification.json", "summary.md", "validation.png", "validation.svg",
                           "residuals.png", "residuals.svg"}) {
    EXPECT_TRUE(names.count(name)) << name;
  }
  expect_valid_png(out / "validation.png");
  expect_valid_svg(out / "validation.svg");
  expect_valid_png(out / "residuals.png");
  expect_valid_svg(out / "residuals.svg");

  const nlohmann::json json = nlohmann::json::parse(read_file(out / "identification.json"));
  EXPECT_EQ(json["sample_time_s"], kTs);
  EXPECT_EQ(json["estimation_samples"], 1800);
  EXPECT_EQ(json["validation_samples"], 1200);
  EXPECT_EQ(json["mean_removal"], "none");
  ASSERT_EQ(json["families"].size(), 2u);
  const nlohmann::json& arx = json["families"][0];
  const nlohmann::json& armax = json["families"][1];
  EXPECT_EQ(arx["family"], "ARX");
  EXPECT_EQ(arx["orders"], nlohmann::json({{"na", 3}, {"nb", 2}, {"nc", 0}, {"nk", 2}}));
  EXPECT_EQ(armax["family"], "ARMAX");
  EXPECT_EQ(armax["orders"], nlohmann::json({{"na", 3}, {"nb", 2}, {"nc", 1}, {"nk", 2}}));
  EXPECT_EQ(json["best_family"], "ARMAX");
  EXPECT_EQ(armax["a"].size(), 4u);
  EXPECT_EQ(armax["b"].size(), 2u);
  EXPECT_EQ(armax["c"].size(), 2u);
  EXPECT_NEAR(armax["c"][1].get<double>(), -0.7, 0.05);
  EXPECT_EQ(armax["validation_residuals"]["autocorrelation"].size(), 26u);
  EXPECT_EQ(armax["validation_residuals"]["input_crosscorrelation"].size(), 26u);
  EXPECT_TRUE(armax["validation_residuals"]["pass"].get<bool>());
  EXPECT_GT(armax["validation_fit"]["simulation_percent"].get<double>(), 90.0);
  EXPECT_EQ(arx["structures_searched"], 2);
  EXPECT_EQ(armax["structures_searched"], 2);
  EXPECT_EQ(armax["ranking"].size(), 2u);
  EXPECT_EQ(armax["ranking"][0]["orders"], armax["orders"]);

  const std::string summary = read_file(out / "summary.md");
  EXPECT_NE(summary.find("| ARX | [3 2 0 2] |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| ARMAX | [3 2 1 2] |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("`A(z) = 1 - 1.29"), std::string::npos) << summary;
  EXPECT_NE(summary.find("`B(z) = 0.095"), std::string::npos) << summary;
  EXPECT_NE(summary.find("z^-2 + 0.04"), std::string::npos) << summary;
  EXPECT_NE(summary.find("`C(z) = 1 - 0.7"), std::string::npos) << summary;
  EXPECT_NE(summary.find("Chosen: **ARMAX [3 2 1 2]**"), std::string::npos) << summary;
}

TEST_F(IdentificationOutputs, RefusesARecordThatIsNotTheReports) {
  TempDir tmp;
  EXPECT_THROW(write_identification_outputs(report_, data_.u, data_.y, 0.01, tmp.path()),
               std::invalid_argument);
  EXPECT_THROW(write_identification_outputs(report_, data_.u.head(2999), data_.y.head(2999), kTs,
                                            tmp.path()),
               std::invalid_argument);
}

TEST(IdentificationJson, NanFitsBecomeNull) {
  sysid::IdentificationReport report;
  report.sample_time_s = kTs;
  sysid::FamilyIdentification family;
  family.validation_fit.simulation_percent = std::nan("");
  report.families.push_back(family);
  const nlohmann::json json = nlohmann::json::parse(to_json(report).dump());
  EXPECT_TRUE(json["families"][0]["validation_fit"]["simulation_percent"].is_null());
  EXPECT_EQ(json["best_family"], "ARX");
}

}  // namespace
}  // namespace testbed::report
