#pragma once
// The files of one force-loop identification (sysid/closed_loop_identification.h): the report
// as JSON, a short Markdown summary, and the two validation plots of thesis section 4.3.5
// (Figure 4.17, model vs validation data; Figure 4.18, residual correlations).
//
//   file                      content
//   identification.json       to_json(report)
//   summary.md                summary_markdown(report)
//   validation.png / .svg     measured validation force vs each family's free-run output [N]
//   residuals.png / .svg      r_ee (lags 1..M) and r_eu (lags 0..M) of each family's one-step
//                             residuals on validation data, the 99 % band dashed
//
// sysid computes and never writes; this is where its results meet the file system.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "sysid/closed_loop_identification.h"

namespace testbed::report {

// Every number of the report: split, offsets, and per family the orders, the polynomials
// (a = [1, a1..], b = [b0..] multiplying z^-nk.., c = [1, c1..]), fits, the residual analysis
// with its correlation sequences, and the ranking. NaN fits become null.
nlohmann::json to_json(const sysid::IdentificationReport& report);

// A Markdown table (family, orders, fits, residual tests) and the polynomials in z^-1.
std::string summary_markdown(const sysid::IdentificationReport& report);

// Writes the files above into out_dir (created if needed) and returns their paths. u, y and ts_s
// must be the record the report was made from (std::invalid_argument otherwise); the plots show
// forces in the record's units, offsets added back.
std::vector<std::filesystem::path> write_identification_outputs(
    const sysid::IdentificationReport& report, const Eigen::VectorXd& u, const Eigen::VectorXd& y,
    double ts_s, const std::filesystem::path& out_dir);

}  // namespace testbed::report
