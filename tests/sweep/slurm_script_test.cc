// The batch script: one array task per unfinished run, each running `sweep run-one`.
#include "sweep/slurm_script.h"

#include <gtest/gtest.h>

namespace testbed::sweep_test {
namespace {

TEST(SlurmScript, ArrayRangesCompressConsecutiveIndices) {
  EXPECT_EQ(sweep::array_ranges({0, 1, 2, 3, 4, 7, 9, 10, 11}), "0-4,7,9-11");
  EXPECT_EQ(sweep::array_ranges({5}), "5");
  EXPECT_EQ(sweep::array_ranges({}), "");
}

TEST(SlurmScript, ArrayTasksRunOneRunEachWithTheOptions) {
  sweep::SlurmScriptInput in{"testbed-s",       "/opt/tb/testbed",
                             "/data/s.yaml",    "/data/out",
                             "/data/out/slurm", {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}};
  sweep::SlurmOptions o{"short", "10:00", 3};
  const std::string s = sweep::slurm_batch_script(in, o);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_NE(s.find("#SBATCH --array=0-11%3\n"), std::string::npos) << s;
  EXPECT_NE(s.find("#SBATCH --partition=short\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --time=10:00\n"), std::string::npos);
  EXPECT_NE(s.find("#SBATCH --output=/data/out/slurm/task_%A_%a.out\n"), std::string::npos);
  EXPECT_NE(s.find("exec '/opt/tb/testbed' sweep run-one '/data/s.yaml' --out '/data/out' "
                   "--index \"$SLURM_ARRAY_TASK_ID\"\n"),
            std::string::npos)
      << s;
  const std::string plain = sweep::slurm_batch_script(in, {});
  EXPECT_NE(plain.find("#SBATCH --array=0-11\n"), std::string::npos);
  EXPECT_EQ(plain.find("--partition"), std::string::npos);
}

}  // namespace
}  // namespace testbed::sweep_test
