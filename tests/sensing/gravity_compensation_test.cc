#include "sensing/gravity_compensation.h"

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "sensing/sensor_model.h"

namespace testbed::sensing {
namespace {

// The truth the synthetic readings are made from.
const Eigen::Vector3d kForceBiasN(1.2, -0.8, 2.5);
const Eigen::Vector3d kTorqueBiasNm(0.15, -0.25, 0.1);
constexpr double kMassKg = 1.5;
const Eigen::Vector3d kCentreOfMassM(0.02, -0.03, 0.08);

// 12 random orientations and their opposites (rotated by pi about world x, so g_s flips).
std::vector<Eigen::Matrix3d> orientations(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  const Eigen::Matrix3d flip = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<Eigen::Matrix3d> rotations;
  for (int i = 0; i < 12; ++i) {
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    rotations.push_back(q.normalized().toRotationMatrix());
  }
  for (int i = 0; i < 12; ++i) rotations.push_back(flip * rotations[i]);
  return rotations;
}

// Static readings: each axis through a SensorModel (bias, white noise), averaged over
// samples_per_pose by its moving-average filter of the same window; the last output at each
// pose is the mean of exactly the samples taken there.
std::vector<FtSample> readings(const std::vector<Eigen::Matrix3d>& rotations,
                               double force_variance_n2, double torque_variance_nm2,
                               int samples_per_pose, std::uint32_t seed) {
  std::vector<SensorModel> axes;
  for (int a = 0; a < 6; ++a) {
    SensorModelParams p;
    p.bias_n = a < 3 ? kForceBiasN(a) : kTorqueBiasNm(a - 3);
    p.noise_variance_n2 = a < 3 ? force_variance_n2 : torque_variance_nm2;
    p.filter_window_samples = samples_per_pose;
    axes.emplace_back(p, seed + static_cast<std::uint32_t>(a));
  }
  std::vector<FtSample> samples;
  for (const Eigen::Matrix3d& r : rotations) {
    const Eigen::Vector3d force = kMassKg * r.transpose() * Eigen::Vector3d(0, 0, -9.81);
    const Eigen::Vector3d torque = kCentreOfMassM.cross(force);
    FtSample s;
    s.rotation_world_sensor = r;
    for (int k = 0; k < samples_per_pose; ++k) {
      for (int a = 0; a < 3; ++a) s.force_n(a) = axes[a].step(force(a));
      for (int a = 0; a < 3; ++a) s.torque_nm(a) = axes[3 + a].step(torque(a));
    }
    samples.push_back(s);
  }
  return samples;
}

void expect_within_percent(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth,
                           double percent, const char* name) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(estimate(i) - truth(i)), percent / 100.0 * std::abs(truth(i)))
        << name << "[" << i << "] = " << estimate(i) << ", truth " << truth(i);
  }
}

double worst_percent(const Eigen::Vector3d& estimate, const Eigen::Vector3d& truth) {
  return 100.0 * ((estimate - truth).cwiseAbs().cwiseQuotient(truth.cwiseAbs())).maxCoeff();
}

void print(const char* label, const GravityCompensation& gc,
           const GravityCompensation::FitReport& report) {
  std::printf(
      "%s: pairs %zu, m %.5f kg (%.3f %%), worst errors: b_F %.3f %%, b_tau %.3f %%, r %.3f %%; "
      "residual RMS %.4f N, %.5f N m; Ceres %s in %d iterations\n",
      label, report.pairs_used, gc.mass_kg(), 100.0 * std::abs(gc.mass_kg() - kMassKg) / kMassKg,
      worst_percent(gc.bias().force_n, kForceBiasN),
      worst_percent(gc.bias().torque_nm, kTorqueBiasNm),
      worst_percent(gc.centre_of_mass_m(), kCentreOfMassM), report.force_residual_rms_n,
      report.torque_residual_rms_nm, report.ceres_converged ? "converged" : "stopped",
      report.ceres_iterations);
}

TEST(GravityCompensation, FindsTheOppositePairs) {
  const std::vector<FtSample> samples = readings(orientations(1u), 0.0, 0.0, 1, 0u);
  const auto pairs = GravityCompensation::find_opposite_pairs(samples);
  ASSERT_EQ(pairs.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    EXPECT_EQ(pairs[i].first, i);
    EXPECT_EQ(pairs[i].second, i + 12);
  }
}

TEST(GravityCompensation, NoiseFreeDataIsRecoveredExactly) {
  const std::vector<FtSample> samples = readings(orientations(1u), 0.0, 0.0, 1, 0u);
  for (bool use_pairs : {true, false}) {
    GravityCompensation::FitReport report;
    const auto pairs = use_pairs ? GravityCompensation::find_opposite_pairs(samples)
                                 : std::vector<std::pair<std::size_t, std::size_t>>{};
    const GravityCompensation gc = GravityCompensation::estimate(samples, pairs, 9.81, &report);
    EXPECT_NEAR(gc.mass_kg(), kMassKg, 1e-10);
    EXPECT_LT((gc.centre_of_mass_m() - kCentreOfMassM).norm(), 1e-10);
    EXPECT_LT((gc.bias().force_n - kForceBiasN).norm(), 1e-10);
    EXPECT_LT((gc.bias().torque_nm - kTorqueBiasNm).norm(), 1e-10);
    EXPECT_LT(report.force_residual_rms_n, 1e-10);
    EXPECT_LT(report.torque_residual_rms_nm, 1e-10);
  }
}

TEST(GravityCompensation, NoisyDataWithOppositePairsRecoversWithinOnePercent) {
  // Force noise 0.01 N^2 (the thesis's value), torque noise 1e-4 (N m)^2, 100 samples per pose.
  const std::vector<FtSample> samples = readings(orientations(1u), 0.01, 1e-4, 100, 11u);
  GravityCompensation::FitReport report;
  const GravityCompensation gc = GravityCompensation::estimate(
      samples, GravityCompensation::find_opposite_pairs(samples), 9.81, &report);
  print("pairs", gc, report);
  EXPECT_EQ(report.pairs_used, 12u);
  EXPECT_TRUE(report.ceres_converged);
  EXPECT_NEAR(gc.mass_kg(), kMassKg, 0.01 * kMassKg);
  expect_within_percent(gc.bias().force_n, kForceBiasN, 1.0, "force bias");
  expect_within_percent(gc.bias().torque_nm, kTorqueBiasNm, 1.0, "torque bias");
  expect_within_percent(gc.centre_of_mass_m(), kCentreOfMassM, 1.0, "centre of mass");
  // The thesis's closed forms (2.12, 2.14) and the Ceres fit agree: the model is linear in m r.
  EXPECT_NEAR(report.linear_mass_kg, gc.mass_kg(), 1e-9);
  EXPECT_LT((report.linear_centre_of_mass_m - gc.centre_of_mass_m()).norm(), 1e-9);
  // Residuals at the averaged noise level: 0.1 N / sqrt(100), 0.01 N m / sqrt(100).
  EXPECT_NEAR(report.force_residual_rms_n, 0.01, 0.003);
  EXPECT_NEAR(report.torque_residual_rms_nm, 0.001, 0.0003);
}

TEST(GravityCompensation, NoisyDataWithoutPairsFitsTheBiasJointly) {
  const std::vector<FtSample> samples = readings(orientations(2u), 0.01, 1e-4, 100, 21u);
  GravityCompensation::FitReport report;
  const GravityCompensation gc = GravityCompensation::estimate(samples, {}, 9.81, &report);
  print("joint", gc, report);
  EXPECT_EQ(report.pairs_used, 0u);
  EXPECT_NEAR(gc.mass_kg(), kMassKg, 0.01 * kMassKg);
  expect_within_percent(gc.bias().force_n, kForceBiasN, 1.0, "force bias");
  expect_within_percent(gc.bias().torque_nm, kTorqueBiasNm, 1.0, "torque bias");
  expect_within_percent(gc.centre_of_mass_m(), kCentreOfMassM, 1.0, "centre of mass");
}

TEST(GravityCompensation, CompensationLeavesTheContactWrench) {
  const std::vector<FtSample> samples = readings(orientations(1u), 0.01, 1e-4, 100, 11u);
  const GravityCompensation gc =
      GravityCompensation::estimate(samples, GravityCompensation::find_opposite_pairs(samples));
  // A new orientation with a contact force at the tool tip (0, 0, 0.15) m.
  const Eigen::Matrix3d r =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized())).toRotationMatrix();
  const Eigen::Vector3d contact_force_n(0.5, -1.0, 4.0);
  const Eigen::Vector3d contact_torque_nm = Eigen::Vector3d(0, 0, 0.15).cross(contact_force_n);
  const Eigen::Vector3d gravity_force_n = kMassKg * r.transpose() * Eigen::Vector3d(0, 0, -9.81);
  Wrench measured;
  measured.force_n = kForceBiasN + gravity_force_n + contact_force_n;
  measured.torque_nm = kTorqueBiasNm + kCentreOfMassM.cross(gravity_force_n) + contact_torque_nm;
  const Wrench c = gc.compensate(r, measured);
  EXPECT_LT((c.force_n - contact_force_n).norm(), 0.05);
  EXPECT_LT((c.torque_nm - contact_torque_nm).norm(), 0.005);
  std::printf("compensation error: force %.4f N, torque %.5f N m\n",
              (c.force_n - contact_force_n).norm(), (c.torque_nm - contact_torque_nm).norm());

  // With the true parameters compensation is exact (eq. 2.16).
  const GravityCompensation truth(Wrench{kForceBiasN, kTorqueBiasNm}, kMassKg, kCentreOfMassM);
  const Wrench exact = truth.compensate(r, measured);
  EXPECT_LT((exact.force_n - contact_force_n).norm(), 1e-12);
  EXPECT_LT((exact.torque_nm - contact_torque_nm).norm(), 1e-12);
}

TEST(GravityCompensation, RejectsBadInput) {
  std::vector<FtSample> samples = readings(orientations(1u), 0.0, 0.0, 1, 0u);
  EXPECT_THROW(GravityCompensation::estimate({}, {}), std::invalid_argument);
  // Not opposite.
  EXPECT_THROW(GravityCompensation::estimate(samples, {{0, 1}}), std::invalid_argument);
  // Out of range.
  EXPECT_THROW(GravityCompensation::estimate(samples, {{0, 99}}), std::invalid_argument);
  // One orientation and its opposite only: the torque bias and centre of mass are not
  // observable without pairs.
  const std::vector<FtSample> two = {samples[0], samples[12]};
  EXPECT_THROW(GravityCompensation::estimate(two, {}), std::invalid_argument);
  // Not a rotation.
  std::vector<FtSample> bad = samples;
  bad[3].rotation_world_sensor(0, 0) *= 2.0;
  EXPECT_THROW(GravityCompensation::estimate(bad, {}), std::invalid_argument);
  // No tool: mass not positive.
  std::vector<FtSample> empty_tool = samples;
  for (FtSample& s : empty_tool) s.force_n = kForceBiasN, s.torque_nm = kTorqueBiasNm;
  EXPECT_THROW(GravityCompensation::estimate(empty_tool, {}), std::invalid_argument);
}

}  // namespace
}  // namespace testbed::sensing
