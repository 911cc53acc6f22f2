#include "kinematics/se3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "tests/kinematics/test_util.h"

namespace testbed::kinematics {
namespace {

using test::kRandomCases;
using test::report;

constexpr double kPi = std::numbers::pi;

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

Eigen::Vector3d random_translation_m(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

// Angles that stress the special cases: zero, tiny, around the Taylor switch, near and at pi.
const double kHardAnglesRad[] = {0.0,        1e-12,      1e-9,       1e-6,        0.99e-4,
                                 1.01e-4,    1e-3,       0.5,        2.69,        2.7,
                                 kPi - 1e-3, kPi - 1e-6, kPi - 1e-9, kPi - 1e-12, kPi};

TEST(Se3, HatVeeAreInversesAndHatIsTheCrossProduct) {
  std::mt19937 rng(1);
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::Vector3d w = random_translation_m(rng), x = random_translation_m(rng);
    EXPECT_LT((hat(w) * x - w.cross(x)).norm(), 1e-15);
    EXPECT_EQ(vee(hat(w)), w);
    Vector6d xi;
    xi << random_translation_m(rng), w;
    EXPECT_EQ(vee(hat(xi)), xi);
  }
}

TEST(Se3, So3ExpMatchesEigenAngleAxis) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(0.0, 3.0 * kPi);
  double worst = 0.0;
  for (int k = 0; k < kRandomCases; ++k) {
    const Eigen::Vector3d n = random_unit(rng);
    const double theta = angle(rng);
    const Eigen::Matrix3d R = so3_exp(theta * n);
    worst = std::max(worst, (R - Eigen::AngleAxisd(theta, n).matrix()).cwiseAbs().maxCoeff());
  }
  for (double theta : kHardAnglesRad) {
    const Eigen::Vector3d n = random_unit(rng);
    const Eigen::Matrix3d R = so3_exp(theta * n);
    worst = std::max(worst, (R - Eigen::AngleAxisd(theta, n).matrix()).cwiseAbs().maxCoeff());
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-15);
  }
  report("so3_exp vs AngleAxis max abs", worst);
  EXPECT_LT(worst, 1e-14);
}

TEST(Se3, So3LogInvertsExpIncludingNearZeroAndNearPi) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  double worst = 0.0;
  auto check = [&](const Eigen::Vector3d& w) {
    const double err = (so3_log(so3_exp(w)) - w).norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-12) << "angle " << w.norm();
  };
  for (int k = 0; k < kRandomCases; ++k) check(angle(rng) * random_unit(rng));
  for (double theta : kHardAnglesRad) {
    if (theta < kPi) {
      for (int k = 0; k < 20; ++k) check(theta * random_unit(rng));
    }
  }
  report("so3 log(exp(w)) - w max norm (|w| < pi)", worst);
  // At exactly pi, w and -w are the same rotation: only exp(log(R)) == R is meaningful.
  for (int k = 0; k < 100; ++k) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(kPi, random_unit(rng)).matrix();
    EXPECT_LT((so3_exp(so3_log(R)) - R).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_NEAR(so3_log(R).norm(), kPi, 1e-14);
  }
}

TEST(Se3, ExpOfLogIsIdentityOnRandomPoses) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  double worst = 0.0;
  auto check = [&](double theta) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(theta, random_unit(rng)).matrix();
    X.translation() = random_translation_m(rng);
    const double err = test::pose_max_abs_diff(se3_exp(se3_log(X)), X);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-12) << "angle " << theta;
  };
  for (int k = 0; k < kRandomCases; ++k) check(angle(rng));
  for (double theta : kHardAnglesRad) check(theta);
  report("se3 exp(log(X)) - X max abs", worst);
}

TEST(Se3, LogOfExpIsIdentityOnTwistsBelowPi) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  double worst = 0.0;
  auto check = [&](double theta) {
    Vector6d xi;
    xi << random_translation_m(rng), theta * random_unit(rng);
    const double err = (se3_log(se3_exp(xi)) - xi).norm();
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-12) << "angle " << theta;
  };
  for (int k = 0; k < kRandomCases; ++k) check(angle(rng));
  for (double theta : kHardAnglesRad) {
    if (theta < kPi) check(theta);
  }
  report("se3 log(exp(xi)) - xi max norm (|w| < pi)", worst);
}

TEST(Se3, Se3ExpOfPureTranslationAndOfRevoluteTwist) {
  Vector6d xi;
  xi << 0.1, -0.2, 0.3, 0.0, 0.0, 0.0;
  const Eigen::Isometry3d X = se3_exp(xi);
  EXPECT_TRUE(X.linear().isIdentity(0.0));
  EXPECT_EQ(X.translation(), Eigen::Vector3d(0.1, -0.2, 0.3));
  // Rotation by pi/2 about the z axis through (1, 0, 0): the origin goes to (1, -1, 0).
  const Eigen::Vector3d w = Eigen::Vector3d::UnitZ(), q(1.0, 0.0, 0.0);
  xi << -w.cross(q), w;
  const Eigen::Isometry3d Y = se3_exp(xi * (kPi / 2.0));
  EXPECT_LT((Y.translation() - Eigen::Vector3d(1.0, -1.0, 0.0)).norm(), 1e-15);
}

TEST(Se3, AdjointConjugatesTwists) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int k = 0; k < 200; ++k) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::AngleAxisd(angle(rng), random_unit(rng)).matrix();
    X.translation() = random_translation_m(rng);
    Vector6d xi;
    xi << random_translation_m(rng), random_translation_m(rng);
    const Eigen::Matrix4d expected = X.matrix() * hat(xi) * X.inverse().matrix();
    EXPECT_LT((hat(Vector6d(adjoint(X) * xi)) - expected).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LT((adjoint(X) * adjoint(X.inverse()) - Matrix6d::Identity()).cwiseAbs().maxCoeff(),
              1e-14);
  }
}

TEST(Se3, BodyErrorTwistMovesCurrentOntoDesired) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (int k = 0; k < 200; ++k) {
    Eigen::Isometry3d X_cur = Eigen::Isometry3d::Identity(), X_des = X_cur;
    X_cur.linear() = Eigen::AngleAxisd(angle(rng), random_unit(rng)).matrix();
    X_cur.translation() = random_translation_m(rng);
    X_des.linear() = Eigen::AngleAxisd(angle(rng), random_unit(rng)).matrix();
    X_des.translation() = random_translation_m(rng);
    const Vector6d err = body_error_twist(X_cur, X_des);
    EXPECT_LT(test::pose_max_abs_diff(X_cur * se3_exp(err), X_des), 1e-12);
  }
  EXPECT_EQ(body_error_twist(Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()),
            Vector6d::Zero());
}

}  // namespace
}  // namespace testbed::kinematics
