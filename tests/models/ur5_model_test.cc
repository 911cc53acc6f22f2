// Tests for models/ur5_draw.xml: names, DH pinning, home keyframe, pen spring/contact law.
#include <cstdio>
#include <random>

#include "tests/models/model_test_util.h"

namespace {
using namespace model_test;

constexpr const char* kFile = "ur5_draw.xml";
const char* kJoints[6] = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
constexpr double kPi = 3.14159265358979323846;
const Dh kUr5{{0.089159, 0, 0, 0.10915, 0.09465, 0.0823},
              {0, -0.425, -0.39225, 0, 0, 0},
              {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0},
              {0, 0, 0, 0, 0, 0}};

TEST(Ur5Model, LoadsWithNamesAndNoWarnings) {
  ModelPtr m = Load(kFile);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->nq, 7);
  EXPECT_EQ(m->nu, 6);
  for (int i = 0; i < 6; i++) {
    int j = Id(m.get(), mjOBJ_JOINT, kJoints[i]);
    EXPECT_EQ(j, i);  // arm joints are qpos/dof 0..5
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    int a = Id(m.get(), mjOBJ_ACTUATOR, kJoints[i]);
    EXPECT_EQ(m->actuator_trnid[2 * a], j);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], i == 2 ? kPi : 2 * kPi);
    EXPECT_DOUBLE_EQ(m->dof_armature[i], 0.1);
  }
  int pen = Id(m.get(), mjOBJ_JOINT, "pen_slide");
  EXPECT_EQ(m->jnt_type[pen], mjJNT_SLIDE);
  EXPECT_DOUBLE_EQ(m->jnt_stiffness[pen], 500);
  EXPECT_DOUBLE_EQ(m->qpos_spring[m->jnt_qposadr[pen]], -0.002);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * pen], 0);
  EXPECT_DOUBLE_EQ(m->jnt_range[2 * pen + 1], 0.006);
  for (const char* s : {"base", "tool0", "pen_tip", "paper_center"}) Id(m.get(), mjOBJ_SITE, s);
  for (const char* g : {"table", "paper", "pen_tip_geom"}) Id(m.get(), mjOBJ_GEOM, g);
  for (const char* b : {"pen_holder", "pen"}) Id(m.get(), mjOBJ_BODY, b);
  for (const char* c : {"overview", "tool_closeup"}) Id(m.get(), mjOBJ_CAMERA, c);
  Id(m.get(), mjOBJ_KEY, "home");
  for (int i = 0; i < 6; i++) {
    EXPECT_DOUBLE_EQ(Numeric(m.get(), "max_joint_speed_rad_s", i), 3.14159265358979);
    EXPECT_DOUBLE_EQ(Numeric(m.get(), "max_joint_torque_Nm", i), i < 3 ? 150 : 28);
  }
  // tool0 -> pen_tip is purely along tool z, 0.12 m, at q = 0
  DataPtr d(mj_makeData(m.get()));
  mj_kinematics(m.get(), d.get());
  Eigen::Isometry3d T =
      RelPose(d.get(), Id(m.get(), mjOBJ_SITE, "tool0"), Id(m.get(), mjOBJ_SITE, "pen_tip"));
  EXPECT_NEAR((T.translation() - Eigen::Vector3d(0, 0, 0.12)).norm(), 0, 1e-12);
  EXPECT_NEAR(Numeric(m.get(), "pen_tip_offset_m"), 0.12, 1e-15);
  mj_step(m.get(), d.get());
  ExpectNoWarnings(d.get());
}

TEST(Ur5Model, Tool0MatchesDhForwardKinematics) {
  ModelPtr m = Load(kFile);
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  int base = Id(m.get(), mjOBJ_SITE, "base"), tool = Id(m.get(), mjOBJ_SITE, "tool0");
  std::mt19937 rng(12345);
  double max_p = 0, max_r = 0;
  for (int n = 0; n < 500; n++) {
    for (int i = 0; i < 6; i++) {
      std::uniform_real_distribution<double> u(m->jnt_range[2 * i], m->jnt_range[2 * i + 1]);
      d->qpos[i] = u(rng);
    }
    mj_kinematics(m.get(), d.get());
    Eigen::Isometry3d T = RelPose(d.get(), base, tool), F = DhFk(kUr5, d->qpos);
    max_p = std::max(max_p, (T.translation() - F.translation()).norm());
    max_r = std::max(max_r, RotAngle(F.linear().transpose() * T.linear()));
  }
  std::printf("UR5 DH pinning: max position error %.3g m, max rotation error %.3g rad\n", max_p,
              max_r);
  EXPECT_LT(max_p, 1e-9);
  EXPECT_LT(max_r, 1e-9);
  // zero pose: arm stretched horizontally
  for (int i = 0; i < 6; i++) d->qpos[i] = 0;
  mj_kinematics(m.get(), d.get());
  Eigen::Vector3d p = RelPose(d.get(), base, tool).translation();
  EXPECT_NEAR((p - Eigen::Vector3d(-0.81725, -0.19145, -0.005491)).norm(), 0, 1e-12);
}

TEST(Ur5Model, HomeKeyframe) {
  ModelPtr m = Load(kFile);
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), Id(m.get(), mjOBJ_KEY, "home"));
  mj_kinematics(m.get(), d.get());
  int tip = Id(m.get(), mjOBJ_SITE, "pen_tip"), pc = Id(m.get(), mjOBJ_SITE, "paper_center");
  int tool = Id(m.get(), mjOBJ_SITE, "tool0");
  Eigen::Vector3d off = SitePos(d.get(), tip) - SitePos(d.get(), pc);
  EXPECT_NEAR((off - Eigen::Vector3d(0, 0, 0.03)).norm(), 0, 1e-9);
  EXPECT_NEAR((SiteMat(d.get(), tool).col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 0, 1e-9);
  // elbow up: elbow above the shoulder and the wrist
  double zs = d->xpos[3 * mj_name2id(m.get(), mjOBJ_BODY, "upper_arm_link") + 2];
  double ze = d->xpos[3 * mj_name2id(m.get(), mjOBJ_BODY, "forearm_link") + 2];
  double zw = d->xpos[3 * mj_name2id(m.get(), mjOBJ_BODY, "wrist_1_link") + 2];
  EXPECT_GT(ze, zs + 0.1);
  EXPECT_GT(ze, zw + 0.1);
  EXPECT_GT(std::abs(std::sin(d->qpos[4])), 0.9);  // wrist far from singular
  EXPECT_GT(std::abs(std::sin(d->qpos[2])), 0.5);  // elbow far from stretched/folded
  // the servos (with gravity compensation as the sim backend does) hold home
  double max_dev = 0;
  for (int k = 0; k < 2000; k++) {
    mj_step1(m.get(), d.get());
    for (int i = 0; i < 6; i++) d->qfrc_applied[i] = d->qfrc_bias[i];
    mj_step2(m.get(), d.get());
    for (int i = 0; i < 6; i++) max_dev = std::max(max_dev, std::abs(d->qpos[i] - d->ctrl[i]));
  }
  std::printf("UR5 home hold: max joint deviation %.3g rad\n", max_dev);
  EXPECT_LT(max_dev, 1e-3);
  ExpectNoWarnings(d.get());
}

// Arm held kinematically (qpos/qvel overwritten every step, plus an inverse-dynamics hold so
// that the free pen dof does not see arm accelerations); pen vertical, rest tip position
// `depth` below the paper top. Checks F_contact = k q + preload + m_pen g.
TEST(Ur5Model, PenContactForceLaw) {
  ModelPtr m = Load(kFile);
  ASSERT_TRUE(m);
  DataPtr d(mj_makeData(m.get()));
  int tip = Id(m.get(), mjOBJ_SITE, "pen_tip"), pc = Id(m.get(), mjOBJ_SITE, "paper_center");
  int pen_j = Id(m.get(), mjOBJ_JOINT, "pen_slide"),
      tip_g = Id(m.get(), mjOBJ_GEOM, "pen_tip_geom");
  int pen_b = Id(m.get(), mjOBJ_BODY, "pen");
  const int qa = m->jnt_qposadr[pen_j], va = m->jnt_dofadr[pen_j];
  const double k = m->jnt_stiffness[pen_j], sref = m->qpos_spring[qa];
  const double mg = m->body_mass[pen_b] * std::abs(m->opt.gravity[2]);
  const double preload = k * (0 - sref);
  for (double depth : {0.001, 0.002, 0.003, 0.004, 0.0057}) {
    mj_resetDataKeyframe(m.get(), d.get(), Id(m.get(), mjOBJ_KEY, "home"));
    mj_kinematics(m.get(), d.get());
    Eigen::Vector3d target = SitePos(d.get(), pc) - Eigen::Vector3d(0, 0, depth);
    ASSERT_LT(SolveIk(m.get(), d.get(), tip, target, Eigen::Vector3d(0, 0, -1)), 1e-12);
    double hold[6];
    for (int i = 0; i < 6; i++) hold[i] = d->ctrl[i] = d->qpos[i];
    d->qpos[qa] = depth;  // start with the tip on the paper top
    std::vector<double> qfrc_c(m->nv, 0.0);
    for (int n = 0; n < 2000; n++) {
      mj_step1(m.get(), d.get());
      for (int i = 0; i < 6; i++) d->qfrc_applied[i] = d->qfrc_bias[i] - qfrc_c[i];
      mj_step2(m.get(), d.get());
      for (int i = 0; i < m->nv; i++) qfrc_c[i] = d->qfrc_constraint[i];
      for (int i = 0; i < 6; i++) {
        d->qpos[i] = hold[i];
        d->qvel[i] = 0;
      }
    }
    mj_forward(m.get(), d.get());
    double sink = 0;
    const double f = ContactNormalForce(m.get(), d.get(), tip_g, &sink);
    const double q = d->qpos[qa];
    const double expect = k * q + preload + mg;
    std::printf(
        "UR5 pen depth %.4f: q %.6f m, F_contact %.5f N, k q + preload + m g %.5f N (err %.2e), "
        "paper sink %.3g m, pen vel %.1e\n",
        depth, q, f, expect, (f - expect) / expect, sink, d->qvel[va]);
    EXPECT_NEAR(f, expect, 0.01 * expect);
    EXPECT_NEAR(q, depth - sink, 0.0003);
    EXPECT_LT(sink, 0.0003);
    EXPECT_GT(q, 0);
    EXPECT_LT(q, m->jnt_range[2 * pen_j + 1]);
    ExpectNoWarnings(d.get());
  }
}

}  // namespace
