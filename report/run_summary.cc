#include "report/run_summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "report/folder_listing.h"
#include "report/html_figure.h"
#include "report/text_escape.h"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

std::string href(const fs::path& relative) { return html_escape(url_path(relative)); }

std::optional<double> num(const RunData& run, const std::string& key) {
  return metric_number(run.flat, key);
}

// A figure with a target: `ok` says whether the value meets it.
void add(std::vector<Headline>& out, const std::string& label, std::optional<double> value,
         const std::string& unit, const std::string& target = {},
         const std::function<bool(double)>& ok = {}) {
  if (!value) return;
  Headline h{label, format_for_page(*value) + (unit.empty() ? "" : " " + unit), target, false,
             false};
  if (ok) {
    h.has_target = true;
    h.passed = ok(*value);
  }
  out.push_back(std::move(h));
}

std::function<bool(double)> at_most(double limit) {
  return [limit](double v) { return v <= limit; };
}
std::function<bool(double)> within(double limit) {
  return [limit](double v) { return std::abs(v) <= limit; };
}

// Seed 2's Table 3.1 (the thesis's simulation): what each controller's step is measured against.
struct ThesisStep {
  const char* controller;
  double rise_s, overshoot_percent, settling_2_s;
};
constexpr ThesisStep kThesisTable31[] = {
    {"pid", 0.07, 2.0, 0.15},
    {"impedance_rls", 0.65, 2.0, 1.15},
    {"lqg", 0.07, 9.0, 0.3},
    {"mpc", 0.25, 8.0, 0.6},
};

void force_headlines(const RunData& run, std::vector<Headline>& out) {
  const auto controller = metric_text(run.flat, "force_control.controller").value_or("");
  const ThesisStep* thesis = nullptr;
  for (const ThesisStep& t : kThesisTable31) {
    if (controller == t.controller) thesis = &t;
  }
  const auto target = [&](double v, const char* unit) {
    return fmt::format("<= {} {} (thesis Table 3.1)", format_for_page(v), unit);
  };
  const std::string step = "force_control.step.";
  if (thesis) {
    add(out, "rise time 10-90 %", num(run, step + "rise_time_10_90_s"), "s",
        target(thesis->rise_s, "s"), at_most(thesis->rise_s));
    add(out, "overshoot", num(run, step + "overshoot_percent"), "%",
        target(thesis->overshoot_percent, "%"), at_most(thesis->overshoot_percent));
    add(out, "settling time (2 %)", num(run, step + "settling_time_2_s"), "s",
        target(thesis->settling_2_s, "s"), at_most(thesis->settling_2_s));
  } else {
    add(out, "rise time 10-90 %", num(run, step + "rise_time_10_90_s"), "s");
    add(out, "overshoot", num(run, step + "overshoot_percent"), "%");
    add(out, "settling time (2 %)", num(run, step + "settling_time_2_s"), "s");
  }
  add(out, "steady-state error", num(run, step + "steady_state_error_N"), "N", "|e| <= 0.1 N",
      within(0.1));
  add(out, "peak force (measured)", num(run, "force_control.force_max_measured_N"), "N");
  add(out, "RLS stiffness error", num(run, "force_control.rls.stiffness_error_percent"), "%",
      "|e| <= 5 %", within(5.0));
}

}  // namespace

std::vector<Headline> headline_figures(const RunData& run) {
  std::vector<Headline> out;
  if (run.metrics.contains("force_control")) {
    force_headlines(run, out);
  } else if (run.metrics.contains("lines")) {
    const auto target_length = num(run, "lines.target_length_mm");
    const auto target_spacing = num(run, "lines.target_spacing_mm");
    for (const char* line : {"line1", "line2"}) {
      const auto length = num(run, fmt::format("lines.{}_length_mm", line));
      if (length && target_length) {
        add(out, fmt::format("{} length error", line), *length - *target_length, "mm",
            "|e| <= 1 mm", within(1.0));
      }
    }
    if (const auto spacing = num(run, "lines.spacing_mm"); spacing && target_spacing) {
      add(out, "spacing error", *spacing - *target_spacing, "mm", "|e| <= 1 mm", within(1.0));
    }
    add(out, "angle between the lines", num(run, "lines.angle_deg"), "deg", "<= 1 deg",
        within(1.0));
    add(out, "straightness, line 1", num(run, "lines.line1_straightness_mm"), "mm", "<= 0.5 mm",
        at_most(0.5));
    add(out, "straightness, line 2", num(run, "lines.line2_straightness_mm"), "mm", "<= 0.5 mm",
        at_most(0.5));
  } else if (run.metrics.contains("drawing")) {
    // The image task's targets (issue "Draw any black-and-white image").
    add(out, "ink vs image skeleton, chamfer mean", num(run, "drawing.fidelity.chamfer_mean_mm"),
        "mm", "< 0.3 mm", [](double v) { return v < 0.3; });
    add(out, "ink vs image skeleton, chamfer p95", num(run, "drawing.fidelity.chamfer_p95_mm"),
        "mm", "< 1 mm", [](double v) { return v < 1.0; });
    add(out, "skeleton within 0.5 mm of ink",
        num(run, "drawing.fidelity.skeleton_within_0_5mm_percent"), "%");
    add(out, "strokes", num(run, "drawing.strokes"), "");
    add(out, "pen-up travel, final tour", num(run, "drawing.pen_up_mm.final"), "mm");
    add(out, "pen-up travel, greedy nearest neighbour", num(run, "drawing.pen_up_mm.greedy"), "mm");
    add(out, "planning time", num(run, "drawing.planning_s"), "s", "< 1 s",
        [](double v) { return v < 1.0; });
  } else if (run.metrics.contains("square")) {
    add(out, "square side error x", num(run, "square.side_x_error_mm"), "mm", "|e| <= 0.5 mm",
        within(0.5));
    add(out, "square side error y", num(run, "square.side_y_error_mm"), "mm", "|e| <= 0.5 mm",
        within(0.5));
    add(out, "perimeter error", num(run, "square.perimeter_error_mm"), "mm", "|e| <= 2 mm",
        within(2.0));
    add(out, "tip tracking error while drawing (rms)", num(run, "tracking.draw_tip_error_rms_mm"),
        "mm", "<= 0.1 mm", at_most(0.1));
  } else {
    add(out, "tip position error (max)", num(run, "tracking.path_position_error_max_mm"), "mm");
  }
  // How fast, for every task.
  add(out, "sim time", num(run, "run.sim_time_s"), "s");
  add(out, "wall time", num(run, "run.wall_time_s"), "s");
  add(out, "real-time factor", num(run, "run.realtime_factor"), "x");
  add(out, "missed control cycles", num(run, "run.missed_cycles"), "", "0", within(0.0));
  return out;
}

std::string stills_strip(const fs::path& run_dir) {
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
    for (const size_t i : picks) {
      const fs::path rel = fs::path("frames") / camera.filename() / frames[i].filename();
      stills += fmt::format("<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>", href(rel),
                            html_escape(rel.generic_string()));
    }
  }
  return stills.empty() ? std::string() : "<div class=\"stills\">" + stills + "</div>\n";
}

std::string summary_section(const RunData& run, const std::vector<RunPlot>& plots) {
  const auto status = metric_text(run.flat, "outcome.status").value_or("unknown");
  const auto message = metric_text(run.flat, "outcome.message");
  const bool completed = status == "completed";
  std::string out = fmt::format(
      "<section id=\"summary\">\n<p class=\"outcome {}\">{} <strong>{}</strong>{}</p>\n",
      completed ? "ok" : "bad", completed ? "&#10004;" : "&#10008;", html_escape(status),
      message && *message != status ? " - " + html_escape(*message) : "");

  const std::vector<Headline> headlines = headline_figures(run);
  if (!headlines.empty()) {
    out +=
        "<table class=\"headline\">\n<tr><th>figure</th><th>value</th><th>target</th>"
        "<th></th></tr>\n";
    for (const Headline& h : headlines) {
      const char* mark = !h.has_target ? "" : h.passed ? "&#10004;" : "&#10008;";
      const char* cls = !h.has_target ? "" : h.passed ? " class=\"pass\"" : " class=\"fail\"";
      out +=
          fmt::format("<tr{}><td>{}</td><td class=\"num\">{}</td><td>{}</td><td>{}</td></tr>\n",
                      cls, html_escape(h.label), html_escape(h.value), html_escape(h.target), mark);
    }
    out += "</table>\n";
  }

  // The main plot: the force trace for force runs, the tip path for drawings, else the first.
  const RunPlot* main_plot = nullptr;
  for (const char* stem : {"force_tracking", "tip_path"}) {
    for (const RunPlot& p : plots) {
      if (!main_plot && p.stem == stem) main_plot = &p;
    }
  }
  if (!main_plot && !plots.empty()) main_plot = &plots.front();
  out += "<div class=\"pair\">\n";
  if (main_plot) out += html_figure(main_plot->files, main_plot->title, "plots");
  if (fs::exists(run.dir / "image.png")) {
    out +=
        "<figure><img src=\"image.png\" alt=\"image\"><figcaption>image.png: the image that "
        "was drawn</figcaption></figure>\n";
  }
  if (fs::exists(run.dir / "paper.png")) {
    out +=
        "<figure><img src=\"paper.png\" alt=\"paper\"><figcaption>paper.png: the ink as it lies "
        "on the paper</figcaption></figure>\n";
  }
  if (fs::exists(run.dir / "strokes.svg")) {
    out +=
        "<figure><img src=\"strokes.svg\" alt=\"strokes\"><figcaption><a "
        "href=\"strokes.svg\">strokes.svg</a>: the planned strokes, in drawing order (mm, for a "
        "pen plotter)</figcaption></figure>\n";
  }
  out += "</div>\n";
  const std::vector<fs::path> videos = sorted_files(run.dir, ".mp4");
  if (!videos.empty()) out += video_figure(videos.front());
  out += stills_strip(run.dir);
  return out + "</section>\n";
}

}  // namespace testbed::report
