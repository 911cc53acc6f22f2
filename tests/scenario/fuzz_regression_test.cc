// Replays the fuzzers' seed corpora and every crash they ever found (fuzz/regressions/): the
// scenario parser must give a Scenario or a ScenarioError, nothing else, for each.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenario/loader.h"

namespace testbed::scenario {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& corpus) {
  std::vector<fs::path> files;
  const fs::path root(TESTBED_SOURCE_DIR "/fuzz");
  if (fs::exists(root / "corpus" / corpus)) {
    for (const auto& e : fs::directory_iterator(root / "corpus" / corpus))
      files.push_back(e.path());
  }
  if (fs::exists(root / "regressions")) {
    for (const auto& e : fs::directory_iterator(root / "regressions")) {
      if (e.path().filename().string().starts_with(corpus + "-")) files.push_back(e.path());
    }
  }
  return files;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(FuzzRegression, ScenarioCorpusParsesOrIsRejectedCleanly) {
  const auto files = inputs("scenario");
  ASSERT_GE(files.size(), 5u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    try {
      parse_scenario(read(f), f.string());
    } catch (const ScenarioError&) {
    }
  }
}

TEST(FuzzRegression, SetOverrideCorpusParsesOrIsRejectedCleanly) {
  const auto files = inputs("set_override");
  ASSERT_GE(files.size(), 3u);
  for (const auto& f : files) {
    SCOPED_TRACE(f.string());
    std::vector<std::string> overrides;
    std::stringstream in(read(f));
    for (std::string line; std::getline(in, line);) overrides.push_back(line);
    try {
      parse_scenario("name: fuzz\n", "fuzz.yaml", overrides);
    } catch (const ScenarioError&) {
    }
  }
}

}  // namespace
}  // namespace testbed::scenario
