// sim/model_queries.h against the numbers written in the model files (models/*.xml).
#include "sim/model_queries.h"

#include <gtest/gtest.h>

namespace testbed::sim {
namespace {

World irb120() { return World(std::string(TESTBED_MODELS_DIR) + "/irb120_fingerprint.xml"); }

TEST(ModelQueries, TheHomeKeyframeIsTheXmlsQpos) {
  const World w = irb120();
  const Eigen::VectorXd q = keyframe_joints(w, {"joint_1", "joint_2", "joint_5"});
  // <key name="home" qpos="-0.0855052936... 0.4291471656... 0.4893970831... 0 0.6522520780...">
  EXPECT_DOUBLE_EQ(q[0], -0.085505293678204516);
  EXPECT_DOUBLE_EQ(q[1], 0.42914716568918088);
  EXPECT_DOUBLE_EQ(q[2], 0.65225207800055107);
}

TEST(ModelQueries, TheProbesSpringAndTheSeriesContactAreTheXmls) {
  const World w = irb120();
  const ToolInModel probe = tool_in_model(w, "probe_rubber", "probe_tip", "probe_tip");
  // <joint name="probe_rubber" range="0 0.012" stiffness="2000" springref="0">
  EXPECT_DOUBLE_EQ(probe.stiffness_N_m, 2000.0);
  EXPECT_DOUBLE_EQ(probe.travel_m, 0.012);
  EXPECT_DOUBLE_EQ(probe.preload_N, 0.0);
  // The shipped scenarios' tool.tip_offset_m: [0, 0, 0.08] from tool0.
  EXPECT_NEAR((probe.p_tool0_tip_m - Eigen::Vector3d(0, 0, 0.08)).norm(), 0.0, 1e-9);
  // Probe 2000 N/m, 5 N s/m in series with the load cell 20000 N/m, 20 N s/m.
  const ContactTruth c = series_contact(w, "probe_rubber", "plate_load_cell");
  EXPECT_NEAR(c.stiffness_N_m, 2000.0 * 20000.0 / 22000.0, 1e-9);
  EXPECT_NEAR(c.damping_N_s_m,
              (5.0 * 20000.0 * 20000.0 + 20.0 * 2000.0 * 2000.0) / (22000.0 * 22000.0), 1e-12);
}

TEST(ModelQueries, CamerasAndSitesByName) {
  const World w = irb120();
  EXPECT_TRUE(has_camera(w, "overview"));
  EXPECT_FALSE(has_camera(w, "no_such_camera"));
  EXPECT_TRUE(has_site(w, "wrist_ft"));
  EXPECT_FALSE(has_site(w, "fp_no_such_sensor"));
  const std::vector<std::string> cameras = camera_names(w);
  EXPECT_NE(std::find(cameras.begin(), cameras.end(), "probe_closeup"), cameras.end());
  EXPECT_NEAR(site_position_in(w, "base", "base").norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace testbed::sim
