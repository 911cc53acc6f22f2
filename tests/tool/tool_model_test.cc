// The pen as the task knows it: compression and contact point from the measured force.
#include <gtest/gtest.h>

#include "tool/tool_model.h"

namespace testbed::tool {
namespace {

TEST(ToolModel, CompressionInvertsTheSpringLawWithTheTipWeight) {
  const ToolModel pen = ToolModel::from(scenario::ToolConfig{});  // 500 N/m, 1 N, 15 g, 6 mm
  const Eigen::Vector3d down(0, 0, -1);
  for (double q : {0.0005, 0.002, 0.005}) {
    const double F = 500.0 * q + 1.0 + 0.015 * 9.81;
    EXPECT_NEAR(pen.compression_m(F, down), q, 1e-12);
  }
  EXPECT_EQ(pen.compression_m(0.5, down), 0.0);      // under the preload: resting on the stop
  EXPECT_EQ(pen.compression_m(100.0, down), 0.006);  // bottomed out
  // Pen horizontal: its weight does not load the spring.
  EXPECT_NEAR(pen.compression_m(2.0, Eigen::Vector3d(1, 0, 0)), 0.002, 1e-12);
}

TEST(ToolModel, TipMovesBackAlongTheToolAxis) {
  const ToolModel pen = ToolModel::from(scenario::ToolConfig{});
  Eigen::Isometry3d X_base_tool0 = Eigen::Isometry3d::Identity();
  X_base_tool0.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix();  // z down
  X_base_tool0.translation() << 0.4, 0.1, 0.2;
  const Eigen::Vector3d p_rest = pen.tip_position_base(X_base_tool0, 0.0);
  EXPECT_LT((p_rest - Eigen::Vector3d(0.4, 0.1, 0.08)).norm(), 1e-12);
  const double F = 500.0 * 0.003 + 1.0 + 0.015 * 9.81;
  EXPECT_LT((pen.tip_position_base(X_base_tool0, F) - Eigen::Vector3d(0.4, 0.1, 0.083)).norm(),
            1e-12);
}

}  // namespace
}  // namespace testbed::tool
