#pragma once
// Figures a benchmark computes itself (ratios, percentiles) as one flat JSON object
// {"name": value}, written to the file named by TESTBED_BENCH_JSON (nothing when unset).
// `make bench` gives each benchmark its own file and tools/bench_summary.py merges them, with
// Google Benchmark's own --benchmark_out files, into build/bench/summary.json.
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

namespace testbed::bench {

inline void write_summary_json(const std::map<std::string, double>& figures) {
  const char* path = std::getenv("TESTBED_BENCH_JSON");
  if (!path || !*path) return;
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [name, value] : figures) out[name] = value;
  std::ofstream(path) << out.dump(2) << "\n";
}

}  // namespace testbed::bench
