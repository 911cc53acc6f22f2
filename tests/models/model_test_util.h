// Shared helpers for the model tests (test-only code; independent of the project's kinematics).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace model_test {

// Every MuJoCo warning printed through mju_user_warning is recorded and fails the test.
inline std::vector<std::string>& Warnings() {
  static std::vector<std::string> w;
  return w;
}
inline void RecordWarning(const char* msg) { Warnings().emplace_back(msg); }

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline std::string ModelPath(const char* file) {
  return std::string(TESTBED_MODELS_DIR) + "/" + file;
}

// Loads a model; fails the test on a load error or a compiler warning.
inline ModelPtr Load(const char* file) {
  mju_user_warning = RecordWarning;
  Warnings().clear();
  char err[1000] = "";
  mjModel* m = mj_loadXML(ModelPath(file).c_str(), nullptr, err, sizeof(err));
  EXPECT_NE(m, nullptr) << "load error: " << err;
  EXPECT_STREQ(err, "") << "load message";
  return ModelPtr(m);
}

inline void ExpectNoWarnings(const mjData* d) {
  for (int i = 0; i < mjNWARNING; i++)
    EXPECT_EQ(d->warning[i].number, 0) << "MuJoCo warning type " << i;
  for (const auto& w : Warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  Warnings().clear();
}

inline int Id(const mjModel* m, mjtObj type, const char* name) {
  int id = mj_name2id(m, type, name);
  EXPECT_GE(id, 0) << "missing " << name;
  return id;
}

// Standard DH: A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
struct Dh {
  std::array<double, 6> d, a, alpha, offset;
};
inline Eigen::Isometry3d DhFk(const Dh& p, const double* q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; i++) {
    Eigen::Isometry3d A = Eigen::Isometry3d::Identity();
    A.rotate(Eigen::AngleAxisd(q[i] + p.offset[i], Eigen::Vector3d::UnitZ()));
    A.translate(Eigen::Vector3d(p.a[i], 0, p.d[i]));
    A.rotate(Eigen::AngleAxisd(p.alpha[i], Eigen::Vector3d::UnitX()));
    T = T * A;
  }
  return T;
}

inline Eigen::Vector3d SitePos(const mjData* d, int s) {
  return Eigen::Vector3d(d->site_xpos + 3 * s);
}
inline Eigen::Matrix3d SiteMat(const mjData* d, int s) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d->site_xmat + 9 * s);
}
// Pose of site `s` in the frame of site `ref`.
inline Eigen::Isometry3d RelPose(const mjData* d, int ref, int s) {
  Eigen::Isometry3d Tr = Eigen::Isometry3d::Identity(), Ts = Eigen::Isometry3d::Identity();
  Tr.linear() = SiteMat(d, ref);
  Tr.translation() = SitePos(d, ref);
  Ts.linear() = SiteMat(d, s);
  Ts.translation() = SitePos(d, s);
  return Tr.inverse() * Ts;
}
inline double RotAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

// Damped least squares IK on the first 6 dofs: site `s` to `target`, site z axis to `zdes`
// (rotation about zdes free). Other dofs untouched. Returns the final residual norm.
inline double SolveIk(const mjModel* m, mjData* d, int s, const Eigen::Vector3d& target,
                      const Eigen::Vector3d& zdes) {
  double res = 1;
  std::vector<double> jp(3 * m->nv), jr(3 * m->nv);
  for (int it = 0; it < 500; it++) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = target - SitePos(d, s);
    e.tail<3>() = SiteMat(d, s).col(2).cross(zdes);
    res = e.norm();
    if (res < 1e-13) break;
    mj_jacSite(m, d, jp.data(), jr.data(), s);
    Eigen::Matrix<double, 6, 6> J;
    for (int r = 0; r < 3; r++)
      for (int c = 0; c < 6; c++) {
        J(r, c) = jp[r * m->nv + c];
        J(r + 3, c) = jr[r * m->nv + c];
      }
    Eigen::Matrix<double, 6, 1> dq =
        J.transpose() *
        (J * J.transpose() + 1e-12 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(e);
    double mx = dq.cwiseAbs().maxCoeff();
    if (mx > 0.1) dq *= 0.1 / mx;
    for (int i = 0; i < 6; i++) d->qpos[i] += dq[i];
  }
  mj_kinematics(m, d);
  return res;
}

inline double Numeric(const mjModel* m, const char* name, int i = 0) {
  int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  EXPECT_GE(id, 0) << "missing numeric " << name;
  if (id < 0) return NAN;
  EXPECT_LT(i, m->numeric_size[id]);
  return m->numeric_data[m->numeric_adr[id] + i];
}

// Sum of contact normal forces on geom g (and contact penetration depth, max over contacts).
inline double ContactNormalForce(const mjModel* m, const mjData* d, int g,
                                 double* depth = nullptr) {
  double f = 0, pen = 0;
  for (int i = 0; i < d->ncon; i++) {
    const mjContact& c = d->contact[i];
    if (c.geom1 != g && c.geom2 != g) continue;
    mjtNum r[6];
    mj_contactForce(m, d, i, r);
    f += r[0];
    pen = std::max(pen, -c.dist);
  }
  if (depth) *depth = pen;
  return f;
}

}  // namespace model_test
