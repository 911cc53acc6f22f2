// Replays the sweep-file fuzzer's seed corpus and every crash it found (fuzz/regressions/
// sweep_file-*): the reader and the plan give runs or a ScenarioError, nothing else, for each.
#include <gtest/gtest.h>

#include "scenario/scenario_error.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_plan.h"
#include "tests/sweep/sweep_test_helpers.h"

namespace testbed::sweep_test {
namespace {

namespace fs = std::filesystem;

TEST(FuzzRegression, SweepFileCorpusParsesOrIsRejectedCleanly) {
  const fs::path root = fs::path(TESTBED_SOURCE_DIR) / "fuzz";
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(root / "corpus/sweep_file"))
    files.push_back(e.path());
  if (fs::exists(root / "regressions")) {
    for (const auto& e : fs::directory_iterator(root / "regressions")) {
      if (e.path().filename().string().starts_with("sweep_file-")) files.push_back(e.path());
    }
  }
  ASSERT_GE(files.size(), 4u);
  int planned = 0;
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    try {
      // Named as the fuzzer names its inputs, so base: resolves to the corpus's base.yaml.
      const sweep::SweepFile s =
          sweep::parse_sweep_text(read_text(f), root / "corpus/sweep_file/fuzz.yaml");
      planned += static_cast<int>(sweep::expand_plan(s).size());
    } catch (const scenario::ScenarioError&) {
    }
  }
  EXPECT_EQ(planned, 200 + 8);  // grid.yaml and random.yaml
}

}  // namespace
}  // namespace testbed::sweep_test
