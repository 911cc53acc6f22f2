// The MuJoCo world wrapper: load errors name the file, warnings become errors, name lookups
// fail clearly; and the kinematics the controllers use (kinematics/robots.cc) equal the models'.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "kinematics/robots.h"
#include "sim/world.h"

namespace testbed::sim {
namespace {

namespace fs = std::filesystem;

fs::path write_model(const std::string& name, const std::string& xml) {
  const fs::path p = fs::temp_directory_path() / ("testbed_sim_test_" + name + ".xml");
  std::ofstream(p) << xml;
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const SimError& e) {
    return e.what();
  }
  return "no error";
}

TEST(World, MissingAndBrokenModelsNameTheFile) {
  EXPECT_EQ(error_of([] { World w("/nonexistent/m.xml"); }),
            "/nonexistent/m.xml: model file not found");
  const fs::path broken = write_model("broken", "<mujoco><worldbody><body></mujoco>");
  const std::string e = error_of([&] { World w(broken); });
  EXPECT_EQ(e.rfind(broken.string() + ": ", 0), 0u) << e;
}

TEST(World, AnUnstableSimulationIsAnErrorNotANumber) {
  // A stiff spring integrated explicitly far beyond its stable step: qacc blows up.
  const fs::path p = write_model("unstable", R"(
    <mujoco><option timestep="0.1" integrator="Euler"/>
      <worldbody><body><joint name="j" type="slide" stiffness="1e9"/>
        <geom type="sphere" size="0.1" mass="0.001"/></body></worldbody></mujoco>)");
  World w(p);
  w.mutable_data()->qpos[0] = 0.1;
  const std::string e = error_of([&] {
    for (int i = 0; i < 1000; ++i) w.step();
  });
  EXPECT_NE(e.find("MuJoCo warning"), std::string::npos) << e;
  EXPECT_NE(e.find("unstable simulation"), std::string::npos) << e;
}

TEST(World, UnknownNamesAreErrorsNamingTheModel) {
  World w(std::string(TESTBED_MODELS_DIR) + "/ur5_draw.xml");
  EXPECT_NE(error_of([&] { w.id(mjOBJ_SITE, "nose"); }).find("no site named 'nose'"),
            std::string::npos);
  EXPECT_EQ(w.custom_numeric("max_joint_speed_rad_s").size(), 6u);
}

void expect_chain_matches_model(const std::string& model, const kinematics::RobotSpec& robot) {
  World w(std::string(TESTBED_MODELS_DIR) + "/" + model);
  std::mt19937 rng(11);
  double worst_m = 0.0, worst_rad = 0.0;
  for (int n = 0; n < 300; ++n) {
    Eigen::VectorXd q(6);
    for (int i = 0; i < 6; ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.q_min_rad[i], robot.q_max_rad[i])(rng);
      w.mutable_data()->qpos[w.joint_qpos_address(robot.joint_names[static_cast<size_t>(i)])] =
          q[i];
    }
    mj_kinematics(w.model(), w.mutable_data());
    const Eigen::Isometry3d X_model = w.site_pose_W("base").inverse() * w.site_pose_W("tool0");
    const Eigen::Isometry3d X_dh = robot.chain.flange_pose(q);
    worst_m = std::max(worst_m, (X_model.translation() - X_dh.translation()).norm());
    worst_rad = std::max(worst_rad,
                         Eigen::AngleAxisd(X_model.linear().transpose() * X_dh.linear()).angle());
  }
  EXPECT_LT(worst_m, 1e-9);
  EXPECT_LT(worst_rad, 1e-9);
}

TEST(World, Ur5KinematicsOfTheControllersEqualTheModel) {
  expect_chain_matches_model("ur5_draw.xml", kinematics::ur5_spec());
}

TEST(World, Irb120KinematicsOfTheControllersEqualTheModel) {
  expect_chain_matches_model("irb120_fingerprint.xml", kinematics::irb120_spec());
  // And the calibration pose: tool0 0.374 m forward, 0.630 m up.
  const Eigen::Vector3d p =
      kinematics::irb120_chain().flange_pose(Eigen::VectorXd::Zero(6)).translation();
  EXPECT_LT((p - Eigen::Vector3d(0.374, 0.0, 0.630)).norm(), 1e-12);
}

}  // namespace
}  // namespace testbed::sim
