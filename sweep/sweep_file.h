#pragma once
// A sweep file: one base scenario run many times with different `--set` overrides (a grid of
// values and/or seeded random samples), the metrics.json figures to collect from each run, and
// the folder the runs go to. Format and an example: docs/sweeps.md.
//
// Parsing is strict like the scenario schema: an unknown key, a wrong type or a missing base
// scenario is a scenario::ScenarioError naming the sweep file, line, column and key.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace testbed::sweep {

// One swept `--set` key and the values it takes in the grid, already expanded to the text
// given to `--set key=value`.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

// A random sample's source for one key: uniform or log-uniform reals, integers (inclusive) or a
// choice among values.
struct RandomKey {
  enum class Kind { kUniform, kLogUniform, kInteger, kChoice };
  std::string key;
  Kind kind = Kind::kUniform;
  double low = 0.0, high = 0.0;
  std::vector<std::string> choices;
};

struct RandomSamples {
  int count = 0;  // 0: no random part
  uint64_t seed = 1;
  std::vector<RandomKey> keys;
};

// A figure collected from every run: a column name and the dotted metrics.json key path
// (report::flatten_metrics' spelling, e.g. force_control.step.settling_time_2_s).
struct Figure {
  std::string name;
  std::string metric;
};

struct SweepFile {
  std::filesystem::path file;      // the sweep file itself
  std::string name;                // default: the file's stem
  std::filesystem::path base;      // the base scenario (made absolute, checked to exist)
  std::vector<std::string> fixed;  // set: overrides every run gets ("key=value")
  std::vector<GridAxis> grid;      // in file order; the first key varies slowest
  RandomSamples random;
  std::vector<Figure> figures;
  std::filesystem::path out_dir;               // out: (relative to the sweep file), made absolute
  std::vector<int> finished_exit_codes = {0};  // exit codes that count as a finished run
  // Where each swept key is written (file:line:col), for errors found later in a run's scenario.
  std::map<std::string, std::string> key_where;

  // Every swept key (grid first, then random), in order: the columns of the results table.
  std::vector<std::string> swept_keys() const;
  // file:line:col of a swept or fixed key, or the file's name alone.
  std::string where(const std::string& key) const;
};

// Runs in one sweep at most (grid points x random samples).
inline constexpr int kMaxRuns = 1000000;

SweepFile parse_sweep_file(const std::filesystem::path& file);
SweepFile parse_sweep_text(const std::string& yaml_text, const std::filesystem::path& file);

// True if the YAML text looks like a sweep file (a top-level `base:` and no `cell:`), so
// `testbed validate` can take either kind of file.
bool looks_like_sweep_file(const std::filesystem::path& file);

}  // namespace testbed::sweep
