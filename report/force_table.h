#pragma once
// The step-response table of force-control runs: one row per run from its metrics.json
// force_control section, plus rows quoted from a published table, rendered as Markdown, CSV
// and HTML. Missing or null metrics show as "-".
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "report/run_data.h"

namespace testbed::report {

// A row of a published step-response table, printed verbatim beside ours (the thesis gives
// bounds such as "<2%", so these are text, not numbers).
struct ForceBaselineRow {
  std::string controller;  // metrics force_control.controller it compares with, e.g. "pid"
  std::string label;       // e.g. "PID"
  std::string source;      // e.g. "thesis Table 3.1"
  std::string rise_time_10_90_s;
  std::string rise_time_5_95_s;
  std::string overshoot_percent;
  std::string settling_time_5_s;
  std::string settling_time_2_s;
};

struct ForceTableColumn {
  std::string key;     // dotted metrics.json key; also the CSV header
  std::string header;  // for people, with units
  bool numeric;        // right-aligned in HTML
  bool optional;       // left out of a Markdown/HTML table where no row has it (not of the CSV)
};

// Every column, in table order.
const std::vector<ForceTableColumn>& force_table_columns();

struct ForceTableRow {
  std::string label;
  std::string origin;                            // the run folder's name, or the baseline's source
  std::optional<std::filesystem::path> run_dir;  // to link the run's report.html
  std::vector<std::string> cells;                // one per force_table_columns() entry
};

ForceTableRow force_table_row(const std::string& label, const RunData& run);
ForceTableRow force_table_row(const ForceBaselineRow& baseline);

// `ours` with each baseline row placed right after the first row whose controller it names
// (force_control.controller), the others at the end.
std::vector<ForceTableRow> with_baseline(const std::vector<ForceTableRow>& ours,
                                         const std::vector<ForceBaselineRow>& baseline);

// A Markdown table: name (the row label), run (folder or source), then the columns.
std::string force_table_markdown(const std::vector<ForceTableRow>& rows);
// An HTML table; labels link to each run's report.html relative to `page_dir` when it exists.
std::string force_table_html(const std::vector<ForceTableRow>& rows,
                             const std::filesystem::path& page_dir);
// The CSV header line (table,label,run,<column keys>) and the lines of `rows`, each starting
// with `table` (which table of the study the row belongs to).
std::string force_table_csv_header();
std::string force_table_csv_rows(const std::vector<ForceTableRow>& rows, const std::string& table);

}  // namespace testbed::report
