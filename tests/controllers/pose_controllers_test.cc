// The seed's three tool-pose controllers (seed 1, section 4: IkController, ResolvedRate,
// JacobianTranspose) on the UR5 with a 0.12 m pen: convergence to a static pose, tracking a
// 50 mm line at 20 mm/s, singular holds, IK no-solution, speed limits, parameter checks.
// Every error is measured with the independent DhChain forward kinematics (the controllers use
// the PoE chain). The measured numbers are printed as "[ measured ]" lines.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "controllers/cartesian_path.h"
#include "controllers/ik_controller.h"
#include "controllers/jacobian_transpose.h"
#include "controllers/resolved_rate.h"
#include "controllers/tool_frame.h"
#include "kinematics/manipulability.h"
#include "kinematics/robots.h"

namespace testbed::controllers {
namespace {

using ::testing::HasSubstr;

constexpr double kDt = 0.008;  // 125 Hz, the UR servo period used by the testbed

Eigen::VectorXd home() {
  Eigen::VectorXd q(6);
  q << 2.8965934465011887, -1.4233245393762441, 2.2011200039255541, -2.3485917913442069,
      -1.570796326794897, -0.24500655347430991;
  return q;
}

Eigen::Isometry3d pen_offset() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << 0, 0, 0.12;
  return X;
}

// Independent forward kinematics (standard DH, not the controllers' PoE chain).
Eigen::Isometry3d dh_tool_pose(const Eigen::VectorXd& q) {
  static const kinematics::DhChain chain = kinematics::ur5_chain();
  return chain.tool_pose(q, pen_offset());
}

double position_error_m(const Eigen::VectorXd& q, const Eigen::Isometry3d& X_ref) {
  return (dh_tool_pose(q).translation() - X_ref.translation()).norm();
}

double rotation_error_rad(const Eigen::VectorXd& q, const Eigen::Isometry3d& X_ref) {
  return Eigen::AngleAxisd(dh_tool_pose(q).linear().transpose() * X_ref.linear()).angle();
}

enum class Kind { ik, resolved_rate, jacobian_transpose, jacobian_transpose_ff };

std::string kind_name(Kind kind) {
  switch (kind) {
    case Kind::ik:
      return "IkController";
    case Kind::resolved_rate:
      return "ResolvedRate";
    case Kind::jacobian_transpose:
      return "JacobianTranspose";
    case Kind::jacobian_transpose_ff:
      return "JacobianTransposeFeedForward";
  }
  return "?";
}

// gain_scale multiplies the default gains (ResolvedRate 20 1/s, JacobianTranspose
// 100 rad/(s m^2) and 10 1/s); speed_fraction the UR5's pi rad/s limits.
std::unique_ptr<PoseTracker> make(Kind kind, double gain_scale = 1.0, double speed_fraction = 1.0) {
  const Eigen::VectorXd speed = kinematics::ur5_spec().max_joint_speed_rad_s * speed_fraction;
  switch (kind) {
    case Kind::ik: {
      IkControllerParams p;
      p.max_joint_speed_rad_s = speed;
      return std::make_unique<IkController>(pen_offset(), p);
    }
    case Kind::resolved_rate: {
      ResolvedRateParams p;
      p.position_gain_1_s *= gain_scale;
      p.rotation_gain_1_s *= gain_scale;
      p.max_joint_speed_rad_s = speed;
      return std::make_unique<ResolvedRate>(pen_offset(), p);
    }
    case Kind::jacobian_transpose:
    case Kind::jacobian_transpose_ff: {
      JacobianTransposeParams p;
      p.position_gain_1_s_m2 *= gain_scale;
      p.rotation_gain_1_s *= gain_scale;
      p.feed_forward = kind == Kind::jacobian_transpose_ff;
      p.max_joint_speed_rad_s = speed;
      return std::make_unique<JacobianTranspose>(pen_offset(), p);
    }
  }
  return nullptr;
}

class PoseControllers : public ::testing::TestWithParam<Kind> {};

INSTANTIATE_TEST_SUITE_P(All, PoseControllers,
                         ::testing::Values(Kind::ik, Kind::resolved_rate, Kind::jacobian_transpose,
                                           Kind::jacobian_transpose_ff),
                         [](const auto& info) { return kind_name(info.param); });

void report(const std::string& what, double value, const char* unit) {
  std::printf("[ measured ] %s: %.3e %s\n", what.c_str(), value, unit);
  ::testing::Test::RecordProperty(what, std::to_string(value));
}

Eigen::Isometry3d nearby_target() {
  Eigen::Isometry3d X = dh_tool_pose(home());
  X.translation() += Eigen::Vector3d(0.03, -0.04, -0.02);
  X.rotate(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()));
  return X;
}

bool is_jacobian_transpose(Kind kind) {
  return kind == Kind::jacobian_transpose || kind == Kind::jacobian_transpose_ff;
}

// Every output: finite, and within the joint speed limits.
void expect_sane(const TrackerOutput& out, const Eigen::VectorXd& max_speed_rad_s) {
  ASSERT_TRUE(out.q_cmd_rad.allFinite());
  ASSERT_TRUE(out.qd_cmd_rad_s.allFinite());
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_LE(std::abs(out.qd_cmd_rad_s[i]), max_speed_rad_s[i] * (1.0 + 1e-12)) << "joint " << i;
  }
}

// Static target 5.4 cm and 0.2 rad from home. IkController and ResolvedRate: 2 s;
// JacobianTranspose: 10 s (its slowest rate is ~4 1/s against ResolvedRate's 20 1/s).
TEST_P(PoseControllers, ConvergesToANearbyStaticTarget) {
  const Kind kind = GetParam();
  auto controller = make(kind);
  controller->reset(home());
  ToolReference target;
  target.X_base_tool = nearby_target();
  const Eigen::VectorXd limits = kinematics::ur5_spec().max_joint_speed_rad_s;
  const int steps = is_jacobian_transpose(kind) ? 1250 : 250;
  double time_to_10um_s = -1.0;
  Eigen::VectorXd q = home();
  for (int i = 0; i < steps; ++i) {
    const TrackerOutput out = controller->update(target, kDt);
    ASSERT_EQ(out.status, TrackerStatus::ok) << out.message;
    expect_sane(out, limits);
    q = out.q_cmd_rad;
    if (time_to_10um_s < 0 && position_error_m(q, target.X_base_tool) < 1e-5) {
      time_to_10um_s = (i + 1) * kDt;
    }
  }
  const double position_m = position_error_m(q, target.X_base_tool);
  const double rotation_rad = rotation_error_rad(q, target.X_base_tool);
  report(kind_name(kind) + " final position error", position_m, "m");
  report(kind_name(kind) + " final rotation error", rotation_rad, "rad");
  report(kind_name(kind) + " time to 10 um", time_to_10um_s, "s");
  // IK and RR reach rounding level; JT after 10 s measured ~1e-13 m: asserted 1e-9 m.
  const double bound_m = is_jacobian_transpose(kind) ? 1e-9 : 1e-6;
  EXPECT_LT(position_m, bound_m);
  EXPECT_LT(rotation_rad, bound_m);
  // The controller's own error report agrees with the independent FK.
  const TrackerOutput last = controller->update(target, kDt);
  EXPECT_NEAR(last.position_error_m, position_m, 1e-12);
}

// The rate argument of jacobian_transpose.h, measured: from the same start to the same target,
// the time until the tool is within 10 um (IkController: dead-beat at the speed limits).
TEST(PoseControllerComparison, JacobianTransposeConvergesSlowerThanResolvedRate) {
  const auto time_to_10um_s = [](PoseTracker& controller) {
    controller.reset(home());
    ToolReference target;
    target.X_base_tool = nearby_target();
    for (int i = 0; i < 2500; ++i) {
      const TrackerOutput out = controller.update(target, kDt);
      if (position_error_m(out.q_cmd_rad, target.X_base_tool) < 1e-5) return (i + 1) * kDt;
    }
    return -1.0;
  };
  const double ik_s = time_to_10um_s(*make(Kind::ik));
  const double rr_s = time_to_10um_s(*make(Kind::resolved_rate));
  const double jt_s = time_to_10um_s(*make(Kind::jacobian_transpose));
  EXPECT_GT(ik_s, 0.0);
  EXPECT_LT(ik_s, rr_s);
  EXPECT_LT(rr_s, jt_s);  // measured 0.048 s, 0.40 s, 1.33 s
}

// 20 random starts within 0.1 rad per joint of home, each to a random target pose within
// 0.1 rad per joint of home (fixed seed): all converge (10 s, every controller).
TEST_P(PoseControllers, ConvergesFromRandomNearbyStarts) {
  const Kind kind = GetParam();
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  const auto random_q = [&] {
    Eigen::VectorXd q = home();
    for (Eigen::Index i = 0; i < 6; ++i) q[i] += offset(rng);
    return q;
  };
  double worst_m = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    auto controller = make(kind);
    controller->reset(random_q());
    ToolReference target;
    target.X_base_tool = dh_tool_pose(random_q());
    Eigen::VectorXd q;
    for (int i = 0; i < 1250; ++i) {
      const TrackerOutput out = controller->update(target, kDt);
      ASSERT_EQ(out.status, TrackerStatus::ok) << out.message;
      q = out.q_cmd_rad;
    }
    worst_m = std::max(worst_m, position_error_m(q, target.X_base_tool));
    EXPECT_LT(rotation_error_rad(q, target.X_base_tool), 1e-9);
  }
  report(kind_name(kind) + " worst final position error over 20 random starts", worst_m, "m");
  EXPECT_LT(worst_m, 1e-9);
}

// A 50 mm line along base x at 20 mm/s (quintic, 4.7 s), pen 0.12 m pointing down from home.
// The reference given is the one for the instant of the current command; the output is the
// command for t + dt, so it is compared with the reference at t + dt.
TEST_P(PoseControllers, TracksA50mmLineAt20mmPerSecond) {
  const Kind kind = GetParam();
  auto controller = make(kind);
  controller->reset(home());
  const Eigen::Isometry3d X0 = dh_tool_pose(home());
  ASSERT_NEAR(X0.linear().col(2).z(), -1.0, 1e-12);  // pen pointing down
  Eigen::Isometry3d X1 = X0;
  X1.translation() += Eigen::Vector3d(0.05, 0.0, 0.0);
  const CartesianPath line({{X0, 0.02, false}, {X1, 0.02, true}});
  const Eigen::VectorXd limits = kinematics::ur5_spec().max_joint_speed_rad_s;
  double worst_m = 0.0, worst_rad = 0.0, fastest_rad_s = 0.0;
  for (double t = 0.0; t < line.duration_s() + 0.5; t += kDt) {
    const TrackerOutput out = controller->update(line.at(t), kDt);
    ASSERT_EQ(out.status, TrackerStatus::ok) << out.message;
    expect_sane(out, limits);
    const Eigen::Isometry3d X_ref = line.at(t + kDt).X_base_tool;
    worst_m = std::max(worst_m, position_error_m(out.q_cmd_rad, X_ref));
    worst_rad = std::max(worst_rad, rotation_error_rad(out.q_cmd_rad, X_ref));
    fastest_rad_s = std::max(fastest_rad_s, out.qd_cmd_rad_s.cwiseAbs().maxCoeff());
  }
  report(kind_name(kind) + " max line tracking position error", worst_m, "m");
  report(kind_name(kind) + " max line tracking rotation error", worst_rad, "rad");
  report(kind_name(kind) + " fastest joint on the line", fastest_rad_s, "rad/s");
  // Pure JT lags by about V / lambda (measured 2.5e-3 m); with feed-forward it is exact up to
  // the Euler integration error like RR.
  const double bound_m = kind == Kind::jacobian_transpose ? 3e-3 : 1e-5;
  EXPECT_LT(worst_m, bound_m);
}

// Runs `controller` on a static target until it stops with a non-ok status (at most `steps`),
// checking that every ok command stays out of the singular band and that the stop is a hold.
TrackerOutput run_until_stop(PoseTracker& controller, const Eigen::Isometry3d& X_target,
                             const Eigen::VectorXd& q_start, int steps, int* stop_step) {
  Eigen::VectorXd q_previous = q_start;
  const kinematics::DhChain chain = kinematics::ur5_chain();
  ToolReference target;
  target.X_base_tool = X_target;
  for (int i = 0; i < steps; ++i) {
    TrackerOutput out = controller.update(target, kDt);
    EXPECT_TRUE(out.q_cmd_rad.allFinite() && out.qd_cmd_rad_s.allFinite());
    if (out.status != TrackerStatus::ok) {
      *stop_step = i;
      EXPECT_EQ(out.q_cmd_rad, q_previous);  // hold: the command does not move
      EXPECT_TRUE(out.qd_cmd_rad_s.isZero(0.0));
      return out;
    }
    const double det = kinematics::jacobian_determinant(
        chain.tool_jacobian(out.q_cmd_rad, Eigen::Isometry3d::Identity()));
    EXPECT_GE(std::abs(det), 1e-4) << "step " << i;
    q_previous = out.q_cmd_rad;
  }
  *stop_step = steps;
  return {};
}

// The target needs theta5 = 0 (axes 4 and 6 parallel); the start is home with theta5 = -0.1.
TEST_P(PoseControllers, HoldsBeforeAWristSingularity) {
  const Kind kind = GetParam();
  Eigen::VectorXd q_start = home(), q_singular = home();
  q_start[4] = -0.1;
  q_singular[4] = 0.0;
  auto controller = make(kind);
  controller->reset(q_start);
  int stop_step = 0;
  const TrackerOutput out =
      run_until_stop(*controller, dh_tool_pose(q_singular), q_start, 2500, &stop_step);
  ASSERT_EQ(out.status, TrackerStatus::singular) << "no stop in 20 s";
  EXPECT_THAT(out.message, HasSubstr("|det J| = "));
  EXPECT_THAT(out.message, HasSubstr("below 1e-04"));
  report(kind_name(kind) + " wrist: time to the singular hold", (stop_step + 1) * kDt, "s");
  report(kind_name(kind) + " wrist: |det J| at the hold", std::abs(out.jacobian_determinant),
         "m^3");
  std::printf("[ measured ] %s wrist message: %s\n", kind_name(kind).c_str(), out.message.c_str());
  // It keeps holding.
  ToolReference target;
  target.X_base_tool = dh_tool_pose(q_singular);
  const TrackerOutput again = controller->update(target, kDt);
  EXPECT_EQ(again.status, TrackerStatus::singular);
  EXPECT_EQ(again.q_cmd_rad, out.q_cmd_rad);
}

// The target needs the elbow stretched (theta3 = 0); the start is home with theta3 = 0.1. The
// IK and resolved-rate controllers get the exactly stretched pose. The Jacobian transpose stalls
// short of that one (next test), so it gets the pose 2 cm further out along the shoulder-tool
// line, which it can only approach by stretching the elbow.
TEST_P(PoseControllers, HoldsBeforeAnElbowSingularity) {
  const Kind kind = GetParam();
  Eigen::VectorXd q_start = home(), q_singular = home();
  q_start[2] = 0.1;
  q_singular[2] = 0.0;
  Eigen::Isometry3d X_target = dh_tool_pose(q_singular);
  if (is_jacobian_transpose(kind)) {
    const Eigen::Vector3d p_shoulder(0.0, 0.0, 0.089159);  // d1
    X_target.translation() += 0.02 * (X_target.translation() - p_shoulder).normalized();
  }
  auto controller = make(kind);
  controller->reset(q_start);
  int stop_step = 0;
  const TrackerOutput out = run_until_stop(*controller, X_target, q_start, 2500, &stop_step);
  ASSERT_EQ(out.status, TrackerStatus::singular) << "no stop in 20 s";
  EXPECT_THAT(out.message, HasSubstr("det J"));
  report(kind_name(kind) + " elbow: time to the singular hold", (stop_step + 1) * kDt, "s");
  std::printf("[ measured ] %s elbow message: %s\n", kind_name(kind).c_str(), out.message.c_str());
}

// The pure gradient of the Jacobian transpose vanishes towards a reachable but singular target
// (the radial error enters J^T through sin(theta3)): from theta3 = 0.1 to the exactly stretched
// pose it crawls, still outside the singular band after 20 s (measured: theta3 = 0.060,
// |det J| = 6.4e-4, 0.34 mm from the target). A limitation of the method, documented here.
TEST(JacobianTranspose, StallsShortOfAnExactlyStretchedElbowTarget) {
  Eigen::VectorXd q_start = home(), q_singular = home();
  q_start[2] = 0.1;
  q_singular[2] = 0.0;
  JacobianTranspose controller(pen_offset());
  controller.reset(q_start);
  ToolReference target;
  target.X_base_tool = dh_tool_pose(q_singular);
  TrackerOutput out;
  for (int i = 0; i < 2500; ++i) {
    out = controller.update(target, kDt);
    ASSERT_EQ(out.status, TrackerStatus::ok) << out.message;
  }
  report("JacobianTranspose stretched-elbow target: theta3 after 20 s", out.q_cmd_rad[2], "rad");
  report("JacobianTranspose stretched-elbow target: |det J| after 20 s",
         std::abs(out.jacobian_determinant), "m^3");
  report("JacobianTranspose stretched-elbow target: error after 20 s",
         position_error_m(out.q_cmd_rad, target.X_base_tool), "m");
  EXPECT_GT(std::abs(out.jacobian_determinant), 1e-4);
  EXPECT_LT(position_error_m(out.q_cmd_rad, target.X_base_tool), 1e-3);
}

// Reset at a singular configuration: the first update holds.
TEST_P(PoseControllers, HoldsWhenStartedAtASingularity) {
  Eigen::VectorXd q = home();
  q[4] = 1e-5;  // |det J| ~ 7e-7
  auto controller = make(GetParam());
  controller->reset(q);
  ToolReference target;
  target.X_base_tool = nearby_target();
  const TrackerOutput out = controller->update(target, kDt);
  EXPECT_EQ(out.status, TrackerStatus::singular);
  EXPECT_EQ(out.q_cmd_rad, q);
  EXPECT_TRUE(out.qd_cmd_rad_s.isZero(0.0));
  EXPECT_LT(std::abs(out.jacobian_determinant), 1e-4);
  EXPECT_THAT(out.message, ::testing::StartsWith("|det J| = "));
}

// A target 1.5 m from the base (the UR5 reaches ~0.95 m): IkController reports no_solution at
// once; the others stretch the arm towards it and stop at the elbow singularity.
TEST_P(PoseControllers, AnUnreachableTargetEndsInAHold) {
  const Kind kind = GetParam();
  Eigen::Isometry3d X_far = dh_tool_pose(home());
  X_far.translation() = 1.5 * X_far.translation().normalized();
  auto controller = make(kind);
  controller->reset(home());
  int stop_step = 0;
  const TrackerOutput out = run_until_stop(*controller, X_far, home(), 2500, &stop_step);
  if (kind == Kind::ik) {
    EXPECT_EQ(out.status, TrackerStatus::no_solution);
    EXPECT_EQ(stop_step, 0);
    EXPECT_THAT(out.message, HasSubstr("no IK solution"));
    std::printf("[ measured ] IkController unreachable message: %s\n", out.message.c_str());
  } else {
    EXPECT_EQ(out.status, TrackerStatus::singular);
    report(kind_name(kind) + " unreachable: time to the singular hold", (stop_step + 1) * kDt, "s");
    std::printf("[ measured ] %s unreachable message: %s\n", kind_name(kind).c_str(),
                out.message.c_str());
  }
}

// A far target (0.2 m sideways, 0.1 m up) with limits of 0.1 pi rad/s: no joint ever exceeds
// its limit, the step is scaled (speed_scale < 1) and the fastest joint runs at its limit.
TEST_P(PoseControllers, NeverExceedsTheJointSpeedLimits) {
  const Kind kind = GetParam();
  auto controller = make(kind, 1.0, 0.1);
  controller->reset(home());
  ToolReference far;
  far.X_base_tool = dh_tool_pose(home());
  far.X_base_tool.translation() += Eigen::Vector3d(0.0, 0.2, 0.1);
  const Eigen::VectorXd limits = kinematics::ur5_spec().max_joint_speed_rad_s * 0.1;
  double smallest_scale = 1.0;
  Eigen::VectorXd q_previous = home();
  for (int i = 0; i < 100; ++i) {
    const TrackerOutput out = controller->update(far, kDt);
    ASSERT_EQ(out.status, TrackerStatus::ok) << out.message;
    expect_sane(out, limits);
    EXPECT_LE(((out.q_cmd_rad - q_previous).cwiseAbs() - limits * kDt).maxCoeff(), 1e-12);
    if (out.speed_scale < 1.0) {
      EXPECT_NEAR((out.qd_cmd_rad_s.cwiseAbs().array() / limits.array()).maxCoeff(), 1.0, 1e-12);
    }
    smallest_scale = std::min(smallest_scale, out.speed_scale);
    q_previous = out.q_cmd_rad;
  }
  report(kind_name(kind) + " smallest speed_scale to the far target", smallest_scale, "");
  EXPECT_LT(smallest_scale, 1.0);
}

// The rates of the Jacobian-transpose loop at the drawing pose, as documented in
// jacobian_transpose.h: lambda = eig(K^(1/2) J_b J_b^T K^(1/2)) with the default gains.
TEST(JacobianTranspose, DocumentedRatesAtTheDrawingPose) {
  const JacobianTransposeParams params;
  const ToolFrame tool(pen_offset());
  const kinematics::Matrix6d J = tool.body_jacobian_tool(home());
  kinematics::Vector6d k;
  k << Eigen::Vector3d::Constant(params.position_gain_1_s_m2),
      Eigen::Vector3d::Constant(params.rotation_gain_1_s);
  const kinematics::Matrix6d S = k.cwiseSqrt().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<kinematics::Matrix6d> eig(S * J * J.transpose() * S);
  const double lambda_min = eig.eigenvalues().minCoeff(), lambda_max = eig.eigenvalues().maxCoeff();
  report("JacobianTranspose lambda_min", lambda_min, "1/s");
  report("JacobianTranspose lambda_max", lambda_max, "1/s");
  EXPECT_NEAR(lambda_min, 4.0, 0.05);
  EXPECT_NEAR(lambda_max, 109.0, 0.5);
  EXPECT_LT(lambda_max * kDt, 1.0);
}

// The hold message names the value and the tolerance.
TEST(PoseControllerMessages, SingularMessageFormat) {
  EXPECT_EQ(singular_message("", 3.2e-5, 1e-4), "|det J| = 3.20e-05 below 1e-04");
  EXPECT_EQ(singular_message("at the next command: ", -3.2e-5, 1e-4),
            "at the next command: |det J| = 3.20e-05 below 1e-04");
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no std::invalid_argument";
}

TEST(PoseControllerParams, RejectsWrongSignGainsAndLimits) {
  const Eigen::Isometry3d X = pen_offset();
  {
    ResolvedRateParams p;
    p.position_gain_1_s = -1.0;
    EXPECT_THAT(what_of([&] { ResolvedRate(X, p); }), HasSubstr("position_gain_1_s"));
  }
  {
    ResolvedRateParams p;
    p.rotation_gain_1_s = -1.0;
    EXPECT_THAT(what_of([&] { ResolvedRate(X, p); }), HasSubstr("rotation_gain_1_s"));
  }
  {
    JacobianTransposeParams p;
    p.position_gain_1_s_m2 = -1.0;
    EXPECT_THAT(what_of([&] { JacobianTranspose(X, p); }), HasSubstr("position_gain_1_s_m2"));
  }
  {
    JacobianTransposeParams p;
    p.rotation_gain_1_s = std::nan("");
    EXPECT_THAT(what_of([&] { JacobianTranspose(X, p); }), HasSubstr("rotation_gain_1_s"));
  }
  {
    IkControllerParams p;
    p.singularity_tolerance = -1e-4;
    EXPECT_THAT(what_of([&] { IkController(X, p); }), HasSubstr("singularity_tolerance"));
  }
  {
    IkControllerParams p;
    p.max_joint_speed_rad_s[3] = 0.0;
    EXPECT_THAT(what_of([&] { IkController(X, p); }), HasSubstr("max_joint_speed_rad_s"));
  }
  {
    ResolvedRateParams p;
    p.max_joint_speed_rad_s = Eigen::VectorXd::Ones(5);
    EXPECT_THAT(what_of([&] { ResolvedRate(X, p); }), HasSubstr("max_joint_speed_rad_s"));
  }
  {
    JacobianTransposeParams p;
    p.max_joint_speed_rad_s[0] = -1.0;
    EXPECT_THAT(what_of([&] { JacobianTranspose(X, p); }), HasSubstr("max_joint_speed_rad_s"));
  }
}

TEST_P(PoseControllers, RejectsUpdateBeforeResetAndBadSteps) {
  auto controller = make(GetParam());
  EXPECT_THROW(controller->update({}, kDt), std::logic_error);
  controller->reset(home());
  EXPECT_THROW(controller->update({}, 0.0), std::invalid_argument);
  EXPECT_THROW(controller->update({}, -kDt), std::invalid_argument);
  ToolReference bad;
  bad.V_base_tool[0] = std::nan("");
  EXPECT_THROW(controller->update(bad, kDt), std::invalid_argument);
  EXPECT_THROW(controller->reset(Eigen::VectorXd::Zero(5)), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::controllers
