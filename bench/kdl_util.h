#pragma once
// Shared by the kinematics benchmarks: KDL chains built from a standard-DH table, conversions
// between Eigen and KDL, the pose check the success rates use, and a back-to-back timer.
#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

namespace testbed::bench {

// One KDL segment per standard-DH row: RotZ joint, then Frame::DH (Rz(offset) Tz(d) Tx(a)
// Rx(alpha)), so KDL's q equals the DhChain's q.
inline KDL::Chain kdl_chain_from_dh(const double a_m[6], const double alpha_rad[6],
                                    const double d_m[6], const double theta_offset_rad[6]) {
  KDL::Chain chain;
  for (int i = 0; i < 6; ++i) {
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                     KDL::Frame::DH(a_m[i], alpha_rad[i], d_m[i], theta_offset_rad[i])));
  }
  return chain;
}

inline KDL::JntArray to_kdl(const Eigen::VectorXd& q) {
  KDL::JntArray out(static_cast<unsigned>(q.size()));
  out.data = q;
  return out;
}

inline KDL::Frame to_kdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

inline Eigen::Isometry3d from_kdl(const KDL::Frame& F) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
    X.translation()[r] = F.p[r];
  }
  return X;
}

inline bool pose_matches(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  const Eigen::AngleAxisd aa(a.linear().transpose() * b.linear());
  return (a.translation() - b.translation()).norm() <= tol && std::abs(aa.angle()) <= tol;
}

// Mean ns per call of fn(k) over `repeats` passes through inputs 0..cases-1.
template <typename Fn>
double ns_per_call(int repeats, int cases, Fn&& fn) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) {
    for (size_t k = 0; k < static_cast<size_t>(cases); ++k) fn(k);
  }
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / (repeats * cases);
}

}  // namespace testbed::bench
