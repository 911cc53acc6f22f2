#include "sweep/run_record.h"

#include <fmt/format.h>

#include <deque>
#include <fstream>
#include <nlohmann/json.hpp>

namespace testbed::sweep {

namespace fs = std::filesystem;

fs::path run_dir(const fs::path& out_dir, int index) {
  return out_dir / "runs" / fmt::format("{:04d}", index);
}

RunRecord read_run_record(const fs::path& dir) {
  RunRecord r;
  for (const auto& [name, state] : {std::pair{kFinishedMarker, RunRecord::State::kFinished},
                                    std::pair{kFailedMarker, RunRecord::State::kFailed}}) {
    std::ifstream in(dir / name);
    if (!in) continue;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    // A marker is renamed into place whole, so an unreadable one was edited by hand: treat the
    // run as not done rather than trust it.
    if (!j.is_object() || !j.contains("exit_code")) continue;
    r.state = state;
    r.exit_code = j["exit_code"].get<int>();
    r.wall_s = j.value("wall_s", 0.0);
    r.message = j.value("message", "");
    return r;
  }
  return r;
}

void write_run_record(const fs::path& dir, const RunRecord& record) {
  const bool finished = record.state == RunRecord::State::kFinished;
  const nlohmann::json j{
      {"exit_code", record.exit_code}, {"wall_s", record.wall_s}, {"message", record.message}};
  const fs::path marker = dir / (finished ? kFinishedMarker : kFailedMarker);
  const fs::path tmp = dir / (std::string(marker.filename()) + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << j.dump(2) << "\n";
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot write", tmp.string()));
  }
  fs::remove(dir / (finished ? kFailedMarker : kFinishedMarker));
  fs::rename(tmp, marker);  // atomic on one file system: the marker is there whole or not at all
}

void clear_run_record(const fs::path& dir) {
  fs::remove(dir / kFinishedMarker);
  fs::remove(dir / kFailedMarker);
}

std::string last_lines(const fs::path& file, size_t lines) {
  std::ifstream in(file);
  std::deque<std::string> tail;
  bool in_sanitizer_stats = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    // LeakSanitizer's statistics block ("Suppressions used:" between dashed lines) ends the
    // stderr of a sanitizer build's run; it says nothing about why the run failed.
    if (line == "Suppressions used:") {
      in_sanitizer_stats = true;
      if (!tail.empty() && tail.back().find_first_not_of('-') == std::string::npos) tail.pop_back();
      continue;
    }
    if (in_sanitizer_stats) {
      if (line.find_first_not_of('-') == std::string::npos) in_sanitizer_stats = false;
      continue;
    }
    tail.push_back(line);
    // One line of room: the dashed line that may open a sanitizer block is dropped later.
    if (tail.size() > lines + 1) tail.pop_front();
  }
  while (tail.size() > lines) tail.pop_front();
  std::string s;
  for (const auto& l : tail) s += (s.empty() ? "" : "\n") + l;
  return s;
}

std::string failure_message(const fs::path& run_dir) {
  try {
    std::ifstream in(run_dir / "metrics.json");
    if (in) {
      const nlohmann::json m = nlohmann::json::parse(in);
      const std::string message = m.at("outcome").value("message", "");
      if (!message.empty() && message != "completed") return message;
    }
  } catch (const std::exception&) {
    // A run that died mid-write leaves no readable metrics: its stderr says more.
  }
  return last_lines(run_dir / kStderrFile, 5);
}

}  // namespace testbed::sweep
