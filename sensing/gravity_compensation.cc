#include "sensing/gravity_compensation.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <ceres/ceres.h>
#include <Eigen/Geometry>
#include <Eigen/QR>

namespace testbed::sensing {
namespace {

constexpr double kMinMassKg = 1e-6;  // below this r = (m r) / m is meaningless

void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("GravityCompensation: " + message);
}

Eigen::Vector3d gravity_in_sensor(const Eigen::Matrix3d& rotation_world_sensor,
                                  double gravity_mps2) {
  return rotation_world_sensor.transpose() * Eigen::Vector3d(0.0, 0.0, -gravity_mps2);
}

bool is_rotation(const Eigen::Matrix3d& r) {
  return r.allFinite() && (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
         std::abs(r.determinant() - 1.0) < 1e-6;
}

// Residual of one sample: [F - b_F - m g_s; tau - b_tau - m r x g_s].
struct WrenchResidual {
  WrenchResidual(const Eigen::Vector3d& g_s, const Eigen::Vector3d& force_n,
                 const Eigen::Vector3d& torque_nm)
      : g_s(g_s), force_n(force_n), torque_nm(torque_nm) {}

  template <typename T>
  bool operator()(const T* force_bias, const T* torque_bias, const T* mass, const T* com,
                  T* residual) const {
    const T gx = T(g_s.x()), gy = T(g_s.y()), gz = T(g_s.z());
    const T m = mass[0];
    residual[0] = T(force_n.x()) - force_bias[0] - m * gx;
    residual[1] = T(force_n.y()) - force_bias[1] - m * gy;
    residual[2] = T(force_n.z()) - force_bias[2] - m * gz;
    // r x g = [ry gz - rz gy, rz gx - rx gz, rx gy - ry gx]
    residual[3] = T(torque_nm.x()) - torque_bias[0] - m * (com[1] * gz - com[2] * gy);
    residual[4] = T(torque_nm.y()) - torque_bias[1] - m * (com[2] * gx - com[0] * gz);
    residual[5] = T(torque_nm.z()) - torque_bias[2] - m * (com[0] * gy - com[1] * gx);
    return true;
  }

  Eigen::Vector3d g_s, force_n, torque_nm;
};

}  // namespace

GravityCompensation::GravityCompensation(const Wrench& bias, double mass_kg,
                                         const Eigen::Vector3d& centre_of_mass_m,
                                         double gravity_mps2)
    : bias_(bias),
      mass_kg_(mass_kg),
      centre_of_mass_m_(centre_of_mass_m),
      gravity_mps2_(gravity_mps2) {
  require(std::isfinite(mass_kg), "mass_kg must be finite");
  require(centre_of_mass_m.allFinite(), "centre_of_mass_m must be finite");
  require(bias.force_n.allFinite() && bias.torque_nm.allFinite(), "bias must be finite");
  require(std::isfinite(gravity_mps2) && gravity_mps2 > 0.0, "gravity_mps2 must be > 0");
}

std::vector<std::pair<std::size_t, std::size_t>> GravityCompensation::find_opposite_pairs(
    const std::vector<FtSample>& samples, double tolerance) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  std::vector<bool> used(samples.size(), false);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (used[i]) continue;
    const Eigen::Vector3d gi = gravity_in_sensor(samples[i].rotation_world_sensor, 1.0);
    for (std::size_t j = i + 1; j < samples.size(); ++j) {
      if (used[j]) continue;
      const Eigen::Vector3d gj = gravity_in_sensor(samples[j].rotation_world_sensor, 1.0);
      if ((gi + gj).norm() <= tolerance) {
        pairs.emplace_back(i, j);
        used[i] = used[j] = true;
        break;
      }
    }
  }
  return pairs;
}

GravityCompensation GravityCompensation::estimate(
    const std::vector<FtSample>& samples,
    const std::vector<std::pair<std::size_t, std::size_t>>& opposite_pairs, double gravity_mps2,
    FitReport* report, double opposite_tolerance) {
  require(std::isfinite(gravity_mps2) && gravity_mps2 > 0.0, "gravity_mps2 must be > 0");
  require(!samples.empty(), "no samples");
  const std::size_t k = samples.size();
  std::vector<Eigen::Vector3d> g_s(k);
  for (std::size_t i = 0; i < k; ++i) {
    const FtSample& s = samples[i];
    require(is_rotation(s.rotation_world_sensor),
            "sample " + std::to_string(i) + ": rotation_world_sensor is not a rotation matrix");
    require(s.force_n.allFinite() && s.torque_nm.allFinite(),
            "sample " + std::to_string(i) + ": non-finite force or torque");
    g_s[i] = gravity_in_sensor(s.rotation_world_sensor, gravity_mps2);
  }

  // Bias from opposite pairs (2.4.2).
  Wrench bias;
  const bool bias_from_pairs = !opposite_pairs.empty();
  for (const auto& [i, j] : opposite_pairs) {
    const std::string name = "pair (" + std::to_string(i) + ", " + std::to_string(j) + ")";
    require(i < k && j < k && i != j, name + ": index out of range or repeated");
    require((g_s[i] + g_s[j]).norm() <= opposite_tolerance * gravity_mps2,
            name + ": orientations are not opposite (|g_si + g_sj| = " +
                std::to_string((g_s[i] + g_s[j]).norm()) + " m/s^2)");
    bias.force_n += 0.5 * (samples[i].force_n + samples[j].force_n);
    bias.torque_nm += 0.5 * (samples[i].torque_nm + samples[j].torque_nm);
  }
  if (bias_from_pairs) {
    bias.force_n /= static_cast<double>(opposite_pairs.size());
    bias.torque_nm /= static_cast<double>(opposite_pairs.size());
  }

  // Linear least squares: with pairs, the thesis's 2.12 and 2.14 on bias-free readings; without,
  // the same model with the bias as extra unknowns, F_i = [I g_si] [b_F; m] and
  // tau_i = [I -[g_si]x] [b_tau; c], c = m r.
  const Eigen::Index rows = static_cast<Eigen::Index>(3 * k);
  const Eigen::Index bias_columns = bias_from_pairs ? 0 : 3;
  Eigen::MatrixXd force_design = Eigen::MatrixXd::Zero(rows, bias_columns + 1);
  Eigen::MatrixXd torque_design = Eigen::MatrixXd::Zero(rows, bias_columns + 3);
  Eigen::VectorXd force_stack(rows), torque_stack(rows);
  for (std::size_t i = 0; i < k; ++i) {
    const Eigen::Index r0 = static_cast<Eigen::Index>(3 * i);
    const Eigen::Vector3d& g = g_s[i];
    Eigen::Matrix3d a;  // A_i of eq. 2.15: A_i r = r x g
    a << 0.0, g.z(), -g.y(), -g.z(), 0.0, g.x(), g.y(), -g.x(), 0.0;
    if (!bias_from_pairs) {
      force_design.block<3, 3>(r0, 0).setIdentity();
      torque_design.block<3, 3>(r0, 0).setIdentity();
    }
    force_design.block<3, 1>(r0, bias_columns) = g;
    torque_design.block<3, 3>(r0, bias_columns) = a;
    force_stack.segment<3>(r0) = samples[i].force_n - bias.force_n;
    torque_stack.segment<3>(r0) = samples[i].torque_nm - bias.torque_nm;
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> force_qr(force_design);
  force_qr.setThreshold(1e-9);
  require(force_qr.rank() == force_design.cols(), bias_from_pairs
                                                      ? "mass is not observable"
                                                      : "force bias and mass are not observable: "
                                                        "need at least two gravity directions");
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> torque_qr(torque_design);
  torque_qr.setThreshold(1e-9);
  require(torque_qr.rank() == torque_design.cols(),
          bias_from_pairs
              ? "centre of mass is not observable: need two non-parallel gravity directions"
              : "torque bias and centre of mass are not observable: need three gravity "
                "directions whose tips are not on one line");
  const Eigen::VectorXd force_solution = force_qr.solve(force_stack);
  const Eigen::VectorXd torque_solution = torque_qr.solve(torque_stack);
  double mass_kg = force_solution(bias_columns);
  require(mass_kg > kMinMassKg, "estimated mass " + std::to_string(mass_kg) + " kg is not above " +
                                    std::to_string(kMinMassKg) + " kg");
  Eigen::Vector3d com_m = torque_solution.segment<3>(bias_columns) / mass_kg;
  if (!bias_from_pairs) {
    bias.force_n = force_solution.head<3>();
    bias.torque_nm = torque_solution.head<3>();
  }
  const double linear_mass_kg = mass_kg;
  const Eigen::Vector3d linear_com_m = com_m;

  // Joint nonlinear refinement over all orientations (Ceres).
  double force_bias[3] = {bias.force_n.x(), bias.force_n.y(), bias.force_n.z()};
  double torque_bias[3] = {bias.torque_nm.x(), bias.torque_nm.y(), bias.torque_nm.z()};
  double mass[1] = {mass_kg};
  double com[3] = {com_m.x(), com_m.y(), com_m.z()};
  ceres::Problem problem;
  for (std::size_t i = 0; i < k; ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<WrenchResidual, 6, 3, 3, 1, 3>(
            new WrenchResidual(g_s[i], samples[i].force_n, samples[i].torque_nm)),
        nullptr, force_bias, torque_bias, mass, com);
  }
  if (bias_from_pairs) {
    problem.SetParameterBlockConstant(force_bias);
    problem.SetParameterBlockConstant(torque_bias);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-15;
  options.gradient_tolerance = 1e-15;
  options.parameter_tolerance = 1e-15;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  require(summary.IsSolutionUsable(), "Ceres failed: " + summary.message);
  require(mass[0] > kMinMassKg, "estimated mass " + std::to_string(mass[0]) + " kg is not above " +
                                    std::to_string(kMinMassKg) + " kg");

  GravityCompensation result(
      Wrench{Eigen::Vector3d(force_bias[0], force_bias[1], force_bias[2]),
             Eigen::Vector3d(torque_bias[0], torque_bias[1], torque_bias[2])},
      mass[0], Eigen::Vector3d(com[0], com[1], com[2]), gravity_mps2);

  if (report != nullptr) {
    report->pairs_used = opposite_pairs.size();
    report->ceres_converged = summary.termination_type == ceres::CONVERGENCE;
    report->ceres_iterations = static_cast<int>(summary.iterations.size());
    report->linear_mass_kg = linear_mass_kg;
    report->linear_centre_of_mass_m = linear_com_m;
    double force_ss = 0.0, torque_ss = 0.0;
    for (const FtSample& s : samples) {
      const Wrench c = result.compensate(s.rotation_world_sensor, Wrench{s.force_n, s.torque_nm});
      force_ss += c.force_n.squaredNorm();
      torque_ss += c.torque_nm.squaredNorm();
    }
    report->force_residual_rms_n = std::sqrt(force_ss / static_cast<double>(3 * k));
    report->torque_residual_rms_nm = std::sqrt(torque_ss / static_cast<double>(3 * k));
  }
  return result;
}

Wrench GravityCompensation::gravity_wrench(const Eigen::Matrix3d& rotation_world_sensor) const {
  const Eigen::Vector3d force_n =
      mass_kg_ * gravity_in_sensor(rotation_world_sensor, gravity_mps2_);
  return Wrench{force_n, centre_of_mass_m_.cross(force_n)};
}

Wrench GravityCompensation::compensate(const Eigen::Matrix3d& rotation_world_sensor,
                                       const Wrench& measured) const {
  const Wrench g = gravity_wrench(rotation_world_sensor);
  return Wrench{measured.force_n - bias_.force_n - g.force_n,
                measured.torque_nm - bias_.torque_nm - g.torque_nm};
}

}  // namespace testbed::sensing
