#include "kinematics/ur5_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "kinematics/dh_chain.h"
#include "kinematics/robots.h"
#include "tests/kinematics/test_util.h"

namespace testbed::kinematics {
namespace {

using test::kRandomCases;
using test::report;

constexpr double kPi = std::numbers::pi;

double wrapped_max_abs_diff(const Vector6d& a, const Vector6d& b) {
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    worst = std::max(worst, std::abs(std::remainder(a[i] - b[i], 2.0 * kPi)));
  }
  return worst;
}

struct PoseError {
  double position_m, rotation_rad;
};
PoseError pose_error(const DhChain& dh, const Vector6d& q, const Eigen::Isometry3d& X) {
  const Eigen::Isometry3d X_fk = dh.flange_pose(q);
  return {(X_fk.translation() - X.translation()).norm(),
          test::rotation_angle_rad(X_fk.linear(), X.linear())};
}

TEST(Ur5Ik, GeometryComesFromTheDhChain) {
  const Ur5Geometry g = Ur5Ik().geometry();
  EXPECT_NEAR(g.d1_m, 0.089159, 1e-15);
  EXPECT_NEAR(g.a2_m, -0.425, 1e-15);
  EXPECT_NEAR(g.a3_m, -0.39225, 1e-15);
  EXPECT_NEAR(g.d4_m, 0.10915, 1e-15);
  EXPECT_NEAR(g.d5_m, 0.09465, 1e-15);
  EXPECT_NEAR(g.d6_m, 0.0823, 1e-15);
  EXPECT_THROW(ur5_geometry_from(PoeChain::from_dh(irb120_chain())), std::invalid_argument);
}

TEST(Ur5Ik, EverySolutionReachesRandomReachablePoses) {
  std::mt19937 rng(21);
  const DhChain dh = ur5_chain();
  const Ur5Ik ik;
  double worst_p = 0.0, worst_r = 0.0, worst_q = 0.0;
  std::map<size_t, int> count_histogram;
  for (int k = 0; k < kRandomCases; ++k) {
    const Vector6d q = test::random_ur5_q(rng);
    const Eigen::Isometry3d X = dh.flange_pose(q);
    // Reference 0: the solutions come back in [-pi, pi]; compare with q modulo 2 pi.
    const Ur5IkResult result = ik.solve(X);
    const std::vector<Vector6d> solutions = result.solutions();
    ++count_histogram[solutions.size()];
    ASSERT_FALSE(solutions.empty());
    double nearest = 1e9;
    for (const Vector6d& s : solutions) {
      const PoseError e = pose_error(dh, s, X);
      worst_p = std::max(worst_p, e.position_m);
      worst_r = std::max(worst_r, e.rotation_rad);
      EXPECT_LT(e.position_m, 1e-9);
      EXPECT_LT(e.rotation_rad, 1e-9);
      EXPECT_TRUE((s.array() >= -kPi - 1e-12).all() && (s.array() <= kPi + 1e-12).all());
      nearest = std::min(nearest, wrapped_max_abs_diff(s, q));
    }
    worst_q = std::max(worst_q, nearest);
    EXPECT_LT(nearest, 1e-8) << "generating joints not among the solutions, case " << k;
    for (const Ur5IkBranch& b : result.branches) {
      EXPECT_TRUE(b.status == Ur5IkStatus::kOk || b.status == Ur5IkStatus::kUnreachable)
          << "case " << k << " status " << static_cast<int>(b.status) << " q " << q.transpose();
    }
  }
  report("IK FK(sol) position error max (m)", worst_p);
  report("IK FK(sol) rotation error max (rad)", worst_r);
  report("IK generating q recovered, max wrapped joint error (rad)", worst_q);
  for (const auto& [n, count] : count_histogram) {
    report("IK poses with " + std::to_string(n) + " solutions (of 2000)", count);
  }
}

TEST(Ur5Ik, ReferenceSelectsTheRepresentationWithinLimits) {
  // Joints spread over the full +-2 pi range: with q as reference the exact vector comes back.
  std::mt19937 rng(22);
  const DhChain dh = ur5_chain();
  const RobotSpec spec = ur5_spec();
  const Ur5Ik ik;
  double worst = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Vector6d q = test::random_ur5_q(rng);
    const std::vector<Vector6d> solutions = ik.solve(dh.flange_pose(q), q).solutions();
    double nearest = 1e9;
    for (const Vector6d& s : solutions) {
      nearest = std::min(nearest, (s - q).cwiseAbs().maxCoeff());
      EXPECT_TRUE((s.array() >= spec.q_min_rad.array()).all() &&
                  (s.array() <= spec.q_max_rad.array()).all());
    }
    worst = std::max(worst, nearest);
    const std::optional<Vector6d> closest = closest_solution(solutions, q);
    ASSERT_TRUE(closest.has_value());
    EXPECT_LT((*closest - q).cwiseAbs().maxCoeff(), 1e-8);
  }
  report("IK with reference = q: max joint error of the matching solution (rad)", worst);
  EXPECT_LT(worst, 1e-8);
}

TEST(Ur5Ik, GenericConfigurationHasEightDistinctSolutions) {
  const DhChain dh = ur5_chain();
  Vector6d q;
  q << 0.3, -1.2, 1.4, -0.6, 1.1, 0.5;  // compact pose in front of the base
  const Ur5IkResult result = Ur5Ik().solve(dh.flange_pose(q), q);
  EXPECT_EQ(result.solutions().size(), 8u);
  for (const Ur5IkBranch& b : result.branches) {
    EXPECT_EQ(b.status, Ur5IkStatus::kOk);
    const PoseError e = pose_error(dh, b.q_rad, dh.flange_pose(q));
    EXPECT_LT(e.position_m, 1e-12);
    EXPECT_LT(e.rotation_rad, 1e-12);
  }
}

TEST(Ur5Ik, ClosestSolutionPicksTheNearestOne) {
  const DhChain dh = ur5_chain();
  Vector6d q;
  q << 0.3, -1.2, 1.4, -0.6, 1.1, 0.5;
  const std::vector<Vector6d> solutions = Ur5Ik().solve(dh.flange_pose(q)).solutions();
  Vector6d q_current = q;
  q_current += Vector6d::Constant(0.05);  // the robot is near, not at, the generating joints
  const std::optional<Vector6d> closest = closest_solution(solutions, q_current);
  ASSERT_TRUE(closest.has_value());
  EXPECT_LT((*closest - q).cwiseAbs().maxCoeff(), 1e-9);
  for (const Vector6d& s : solutions) {
    EXPECT_GE((s - q_current).norm(), (*closest - q_current).norm());
  }
  EXPECT_FALSE(closest_solution({}, q).has_value());
}

TEST(Ur5Ik, WristSingularPoseIsReportedAndUsesTheTheta6Hint) {
  const DhChain dh = ur5_chain();
  Vector6d q;
  q << 0.4, -1.3, 1.5, -0.9, 0.0, 0.7;  // theta5 = 0: axes 4 and 6 parallel
  const Eigen::Isometry3d X = dh.flange_pose(q);
  const Ur5IkResult result = Ur5Ik().solve(X, q);
  int wrist_singular = 0;
  for (const Ur5IkBranch& b : result.branches) {
    if (!b.has_solution()) continue;
    // The shoulder branch through q is singular; the other one sees a generic wrist.
    if (b.wrist_singular) {
      ++wrist_singular;
      EXPECT_EQ(b.status, Ur5IkStatus::kWristSingular);
      EXPECT_TRUE(b.theta6_from_hint);
      EXPECT_EQ(b.q_rad[5], q[5]);
    }
    const PoseError e = pose_error(dh, b.q_rad, X);
    EXPECT_LT(e.position_m, 1e-9);
    EXPECT_LT(e.rotation_rad, 1e-9);
  }
  EXPECT_GE(wrist_singular, 2);
  const std::optional<Vector6d> closest = closest_solution(result.solutions(), q);
  ASSERT_TRUE(closest.has_value());
  EXPECT_LT((*closest - q).cwiseAbs().maxCoeff(), 1e-9);

  // Another hint gives another, equally valid theta6 (and a compensating theta4).
  Vector6d hint = q;
  hint[5] = -1.0;
  for (const Ur5IkBranch& b : Ur5Ik().solve(X, hint).branches) {
    if (!b.wrist_singular) continue;
    EXPECT_EQ(b.q_rad[5], -1.0);
    EXPECT_LT(pose_error(dh, b.q_rad, X).position_m, 1e-9);
    EXPECT_LT(pose_error(dh, b.q_rad, X).rotation_rad, 1e-9);
  }
}

TEST(Ur5Ik, ShoulderSingularPoseIsReported) {
  // The wrist point lies on the plane through axis 1 parallel to axes 2-4 when, in DH frame 1,
  // a2 c2 + a3 c23 + d5 sin(theta234) = 0: pick theta2, theta3 and solve for theta4.
  const Ur5Geometry g = Ur5Ik().geometry();
  const double theta2 = -kPi / 2.0, theta3 = 0.2;
  const double theta234 =
      std::asin(-(g.a2_m * std::cos(theta2) + g.a3_m * std::cos(theta2 + theta3)) / g.d5_m);
  Vector6d q;
  q << 0.5, theta2, theta3, theta234 - theta2 - theta3, 0.8, -0.4;
  const DhChain dh = ur5_chain();
  const Eigen::Isometry3d X = dh.flange_pose(q);
  const Ur5IkResult result = Ur5Ik().solve(X, q);
  ASSERT_TRUE(result.reachable());
  for (const Ur5IkBranch& b : result.branches) {
    if (!b.has_solution()) continue;
    EXPECT_TRUE(b.shoulder_singular);
    EXPECT_EQ(b.status, Ur5IkStatus::kShoulderSingular);
    EXPECT_LT(pose_error(dh, b.q_rad, X).position_m, 1e-9);
  }
  // The shoulder branches merge: at most 4 distinct solutions, q among them.
  const std::vector<Vector6d> solutions = result.solutions();
  EXPECT_LE(solutions.size(), 4u);
  EXPECT_LT((*closest_solution(solutions, q) - q).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Ur5Ik, ElbowSingularPoseIsReported) {
  const DhChain dh = ur5_chain();
  Vector6d q;
  q << 0.2, -0.7, 0.0, -1.0, 1.2, 0.3;  // theta3 = 0: upper arm and forearm aligned
  const Eigen::Isometry3d X = dh.flange_pose(q);
  const Ur5IkResult result = Ur5Ik().solve(X, q);
  bool found = false;
  for (const Ur5IkBranch& b : result.branches) {
    if (!b.has_solution() || !b.elbow_singular) continue;
    found = true;
    EXPECT_EQ(b.status, Ur5IkStatus::kElbowSingular);
    EXPECT_LT(pose_error(dh, b.q_rad, X).position_m, 1e-9);
  }
  EXPECT_TRUE(found);
  EXPECT_LT((*closest_solution(result.solutions(), q) - q).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Ur5Ik, ExactSingularitiesAreFlaggedOnRandomConfigurations) {
  // Rounding at an exact singularity must land inside the snap bands. The other joints stay
  // 0.05 rad away from their own singularities: next to a second one the first is ill-posed
  // (e.g. theta5 = 4e-6 moves the computed elbow argument by 1e-12, so a stretched elbow is
  // then solved as two branches 2e-6 rad apart; both still reach the pose to 1e-15).
  std::mt19937 rng(23);
  const DhChain dh = ur5_chain();
  const Ur5Ik ik;
  const Ur5Geometry g = ik.geometry();
  int shoulder_cases = 0;
  for (int k = 0; k < kRandomCases; ++k) {
    Vector6d q = test::random_ur5_q(rng);
    while (std::abs(std::sin(q[2])) < 0.05 || std::abs(std::sin(q[4])) < 0.05) {
      q = test::random_ur5_q(rng);
    }
    const int kind = k % 4;
    if (kind == 0) q[2] = 0.0;                        // elbow stretched
    if (kind == 1) q[2] = (k % 8 == 1) ? kPi : -kPi;  // elbow folded
    if (kind == 2) q[4] = (k % 8 == 2) ? 0.0 : kPi;   // wrist: axes 4 and 6 parallel
    if (kind == 3) {
      // Wrist point on the plane through axis 1 parallel to axes 2-4 (see the test above).
      const double s234 = -(g.a2_m * std::cos(q[1]) + g.a3_m * std::cos(q[1] + q[2])) / g.d5_m;
      if (std::abs(s234) > 1.0) continue;
      q[3] = std::asin(s234) - q[1] - q[2];
      ++shoulder_cases;
    }
    const Eigen::Isometry3d X = dh.flange_pose(q);
    const Ur5IkResult result = ik.solve(X, q);
    bool flagged_branch_has_q = false;
    for (const Ur5IkBranch& b : result.branches) {
      if (!b.has_solution()) continue;
      const PoseError e = pose_error(dh, b.q_rad, X);
      EXPECT_LT(e.position_m, 1e-9) << "case " << k;
      EXPECT_LT(e.rotation_rad, 1e-9) << "case " << k;
      const bool flagged = (kind <= 1 && b.elbow_singular) || (kind == 2 && b.wrist_singular) ||
                           (kind == 3 && b.shoulder_singular);
      if (flagged && wrapped_max_abs_diff(b.q_rad, q) < 1e-6) flagged_branch_has_q = true;
    }
    EXPECT_TRUE(flagged_branch_has_q) << "case " << k << " kind " << kind;
  }
  report("shoulder-singular random cases", shoulder_cases);
}

TEST(Ur5Ik, OutOfReachPoseHasNoSolutions) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(1.5, 0.0, 0.3);  // reach is 0.85 m
  const Ur5IkResult result = Ur5Ik().solve(X);
  EXPECT_FALSE(result.reachable());
  EXPECT_TRUE(result.solutions().empty());
  for (const Ur5IkBranch& b : result.branches) EXPECT_EQ(b.status, Ur5IkStatus::kUnreachable);

  // Wrist point inside the d4 cylinder around axis 1: unreachable for every branch too.
  Eigen::Isometry3d Y = Eigen::Isometry3d::Identity();
  Y.translation() = Eigen::Vector3d(0.0, 0.0, 0.5 + 0.0823);  // tool z up: wrist on axis 1
  const Ur5IkResult on_axis = Ur5Ik().solve(Y);
  EXPECT_FALSE(on_axis.reachable());
  for (const Ur5IkBranch& b : on_axis.branches) EXPECT_EQ(b.status, Ur5IkStatus::kUnreachable);
}

TEST(Ur5Ik, TightLimitsReportOutsideLimits) {
  Vector6d q_min = Vector6d::Constant(-kPi), q_max = Vector6d::Constant(kPi);
  q_min[2] = 0.0;  // elbow only in [0, 1]: the negative-elbow branches fall outside
  q_max[2] = 1.0;
  const Ur5Ik ik(Ur5Ik().geometry(), q_min, q_max);
  Vector6d q;
  q << 0.3, -1.2, 0.8, -0.6, 1.1, 0.5;
  const Ur5IkResult result = ik.solve(ur5_chain().flange_pose(q), q);
  int outside = 0;
  for (const Ur5IkBranch& b : result.branches) {
    if (b.status == Ur5IkStatus::kOutsideLimits) ++outside;
    if (b.has_solution()) {
      EXPECT_TRUE(b.q_rad[2] >= 0.0 && b.q_rad[2] <= 1.0);
    }
  }
  EXPECT_GE(outside, 2);  // at least the negative-elbow branches of q's shoulder
  EXPECT_LT((*closest_solution(result.solutions(), q) - q).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace testbed::kinematics
