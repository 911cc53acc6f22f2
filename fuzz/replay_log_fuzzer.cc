// libFuzzer target: a log.csv to replay (hal/replay/replay_log.h), which may come from any disk.
// The reader must never crash; it either refuses the text with a "file:line: ..." error or
// returns a table whose invariants hold: unique names, a t_s column, every row complete, t_s
// finite and increasing, and a table that prints back (fmt's "{}", as the loop's log writes it)
// to text that reads to the same numbers bit for bit.
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "hal/replay/replay_log.h"

namespace replay = testbed::hal::replay;

namespace {

bool same(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

std::string print(const replay::ReplayLog& log) {
  std::string out;
  for (std::size_t c = 0; c < log.columns().size(); ++c) {
    out += (c ? "," : "") + log.columns()[c];
  }
  out += '\n';
  for (std::size_t r = 0; r < log.rows(); ++r) {
    for (std::size_t c = 0; c < log.columns().size(); ++c) {
      if (c) out += ',';
      out += fmt::format("{}", log.at(r, c));
    }
    out += '\n';
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  replay::ReplayLog log;
  try {
    log = replay::ReplayLog::parse(text, "fuzz.csv");
  } catch (const replay::ReplayLogError& e) {
    if (std::string_view(e.what()).rfind("fuzz.csv:", 0) != 0) std::abort();  // names the file
    return 0;
  }
  const auto t = log.column("t_s");
  if (!t || log.rows() == 0 || log.columns().empty()) std::abort();
  for (std::size_t r = 0; r < log.rows(); ++r) {
    if (!std::isfinite(log.t_s(r))) std::abort();
    if (r > 0 && !(log.t_s(r) > log.t_s(r - 1))) std::abort();
  }
  for (std::size_t c = 0; c < log.columns().size(); ++c) {
    if (log.column(log.columns()[c]) != c) std::abort();  // a name found twice
  }
  const replay::ReplayLog again = replay::ReplayLog::parse(print(log), "again.csv");
  if (again.rows() != log.rows() || again.columns() != log.columns()) std::abort();
  for (std::size_t r = 0; r < log.rows(); ++r) {
    for (std::size_t c = 0; c < log.columns().size(); ++c) {
      if (!same(again.at(r, c), log.at(r, c))) std::abort();
    }
  }
  return 0;
}
