#include "report/run_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "report/folder_listing.h"
#include "report/html_figure.h"
#include "report/html_page.h"
#include "report/run_data.h"
#include "report/run_plots.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

constexpr size_t kStillsPerCamera = 3;

std::string href(const fs::path& relative) { return html_escape(url_path(relative)); }

// Metrics grouped by their top-level section, one table with a header row per section;
// top-level scalars (scenario, seed, ...) go first under "run folder".
std::string metrics_table(const RunData& run) {
  std::map<std::string, std::vector<std::pair<std::string, const FlatMetric*>>> sections;
  std::vector<std::pair<std::string, const FlatMetric*>> general;
  for (const FlatMetric& m : run.flat) {
    const size_t dot = m.key.find_first_of(".[");
    if (dot == std::string::npos || m.key[dot] == '[') {
      general.emplace_back(m.key, &m);
    } else {
      sections[m.key.substr(0, dot)].emplace_back(m.key.substr(dot + 1), &m);
    }
  }
  std::string out = "<table class=\"metrics\">\n<tr><th>metric</th><th>value</th></tr>\n";
  auto rows = [&](const std::string& section, const auto& entries) {
    out +=
        fmt::format("<tr><th class=\"section\" colspan=\"2\">{}</th></tr>\n", html_escape(section));
    for (const auto& [name, metric] : entries) {
      out +=
          fmt::format("<tr><td title=\"{}\">{}</td><td{}>{}</td></tr>\n", html_escape(metric->key),
                      html_escape(name), metric->value.is_number() ? " class=\"num\"" : "",
                      html_escape(format_value(metric->value)));
    }
  };
  if (!general.empty()) rows("run folder", general);
  // "outcome" first: it says whether the other numbers mean anything.
  if (sections.count("outcome")) rows("outcome", sections["outcome"]);
  for (const auto& [section, entries] : sections) {
    if (section != "outcome") rows(section, entries);
  }
  return out + "</table>\n";
}

std::string plots_section(const std::vector<RunPlot>& plots) {
  if (plots.empty()) return "<p class=\"missing\">No plots: log.csv is missing or empty.</p>\n";
  std::string out;
  for (const RunPlot& plot : plots) out += html_figure(plot.files, plot.title, "plots");
  return out;
}

std::string media_section(const fs::path& run_dir) {
  std::string out;
  if (fs::exists(run_dir / "paper.png")) {
    out +=
        "<h2>Paper</h2>\n<figure><img src=\"paper.png\" alt=\"paper\"><figcaption>"
        "paper.png: the ink as it lies on the paper</figcaption></figure>\n";
  }
  const std::vector<fs::path> videos = sorted_files(run_dir, ".mp4");
  if (!videos.empty()) out += "<h2>Videos</h2>\n";
  for (const fs::path& video : videos) {
    const std::string name = video.filename().string();
    out += fmt::format(
        "<figure><video controls preload=\"metadata\" src=\"{}\"></video><figcaption>"
        "<a href=\"{}\">{}</a></figcaption></figure>\n",
        href(video.filename()), href(video.filename()), html_escape(name));
  }
  // First, middle and last frame of each camera: enough to see the motion without loading
  // hundreds of images.
  std::string stills;
  std::error_code ec;
  std::vector<fs::path> cameras;
  if (fs::is_directory(run_dir / "frames", ec)) {
    for (const auto& entry : fs::directory_iterator(run_dir / "frames", ec)) {
      if (entry.is_directory(ec)) cameras.push_back(entry.path());
    }
  }
  std::sort(cameras.begin(), cameras.end());
  for (const fs::path& camera : cameras) {
    const std::vector<fs::path> frames = sorted_files(camera, ".png");
    if (frames.empty()) continue;
    std::vector<size_t> picks = {0, frames.size() / 2, frames.size() - 1};
    picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
    stills +=
        fmt::format("<h3>{}</h3>\n<div class=\"stills\">", html_escape(camera.filename().string()));
    for (size_t i = 0; i < std::min(picks.size(), kStillsPerCamera); ++i) {
      const fs::path rel = fs::path("frames") / camera.filename() / frames[picks[i]].filename();
      stills += fmt::format("<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>", href(rel),
                            html_escape(rel.generic_string()));
    }
    stills += "</div>\n";
  }
  if (!stills.empty()) out += "<h2>Stills</h2>\n" + stills;
  return out;
}

std::string files_section(const fs::path& run_dir) {
  std::string out;
  for (const char* name : {"metrics.json", "scenario.resolved.yaml", "log.csv", "ink.csv"}) {
    if (fs::exists(run_dir / name)) {
      out += fmt::format(" <a href=\"{}\">{}</a>", href(name), html_escape(name));
    }
  }
  return out.empty() ? std::string() : "<p>Files:" + out + "</p>\n";
}

}  // namespace

fs::path write_run_report(const fs::path& run_dir) {
  const RunData run = load_run(run_dir);
  const std::vector<RunPlot> plots = write_run_plots(run, run_dir / "plots");
  std::string body;
  const auto status = metric_text(run.flat, "outcome.status");
  const auto message = metric_text(run.flat, "outcome.message");
  body += fmt::format("<p>Outcome: <strong>{}</strong>{}</p>\n",
                      html_escape(status.value_or("unknown")),
                      message && message != status ? " - " + html_escape(*message) : "");
  body += files_section(run_dir);
  body += "<h2>Metrics</h2>\n" + metrics_table(run);
  body += "<h2>Plots</h2>\n" + plots_section(plots);
  body += media_section(run_dir);
  const fs::path out = run_dir / "report.html";
  write_text_file(out, html_document("Run report: " + run.name(), body));
  return out;
}

}  // namespace testbed::report
