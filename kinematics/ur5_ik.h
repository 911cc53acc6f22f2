#pragma once
// Closed-form inverse kinematics of the UR5's flange (tool0), for UR's standard-DH geometry
// (Hawkins, "Analytic inverse kinematics for the Universal Robots UR-5/UR-10 arms", 2013):
//   theta1 from the wrist point p_05 = p_06 - d6 z_6, which must lie at distance d4 from the
//          plane of the shoulder/elbow/wrist-1 axes (2 branches: "shoulder" sign);
//   theta5 from the angle between z_6 and those parallel axes (2 branches: "wrist" sign);
//   theta6 from the direction of those axes seen in the flange frame;
//   theta2, theta3, theta4 from the remaining planar 3R arm (2 branches: "elbow" sign).
// At most 8 solutions. Singular and unreachable branches are statuses, never NaNs.
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <vector>

#include "kinematics/poe_chain.h"
#include "kinematics/se3.h"

namespace testbed::kinematics {

// UR's DH lengths (m); a2 and a3 are negative in UR's convention.
struct Ur5Geometry {
  double d1_m = 0.0, a2_m = 0.0, a3_m = 0.0, d4_m = 0.0, d5_m = 0.0, d6_m = 0.0;
};

// Reads the DH lengths off a UR-type PoE chain's zero-pose joint axes (ur5_poe() by default),
// so the numbers live only in robots.cc. Throws std::invalid_argument if the axes are not
// laid out like a UR arm at its DH zero (z, -y, -y, -y, -z, -y).
Ur5Geometry ur5_geometry_from(const PoeChain& chain);

enum class Ur5IkStatus {
  kOk,
  kShoulderSingular,  // wrist point at exactly d4 from axis 1: the two shoulder branches merge
  kWristSingular,     // theta5 = 0 or pi: axes 4 and 6 parallel, theta6 free (taken from hint)
  kElbowSingular,     // elbow stretched or folded (theta3 = 0 or pi): elbow branches merge
  kUnreachable,       // wrist point inside the d4 cylinder, or planar arm too short/long
  kOutsideLimits,     // a joint has no 2*pi representation inside the joint limits
};

// One of the 8 branches. Several singularities can hold at once; `status` is the most severe
// (unreachable > outside limits > wrist > shoulder > elbow > ok) and the flags say which hold.
struct Ur5IkBranch {
  int shoulder_sign = 1;  // sign in front of acos(d4 / |p_05,xy|)
  int wrist_sign = 1;     // sign of sin(theta5)
  int elbow_sign = 1;     // sign of sin(theta3)
  Ur5IkStatus status = Ur5IkStatus::kUnreachable;
  bool shoulder_singular = false;
  bool wrist_singular = false;
  bool elbow_singular = false;
  bool theta6_from_hint = false;      // set when wrist_singular: theta6 = q_reference[5]
  Vector6d q_rad = Vector6d::Zero();  // meaningful iff has_solution()

  // A joint vector reaching the pose exactly (singular branches included).
  bool has_solution() const {
    return status != Ur5IkStatus::kUnreachable && status != Ur5IkStatus::kOutsideLimits;
  }
};

struct Ur5IkResult {
  // Index = 4 * (shoulder_sign < 0) + 2 * (wrist_sign < 0) + (elbow_sign < 0).
  std::array<Ur5IkBranch, 8> branches;

  // The distinct solutions (branches that merge at a singularity appear once), branch order.
  std::vector<Vector6d> solutions() const;
  // True if any branch reached the pose.
  bool reachable() const;
};

class Ur5Ik {
 public:
  // A branch inside these bands counts as singular and is snapped onto the singularity.
  // Shoulder and elbow: |acos argument| > 1 - kAcosSingularTol, i.e. within ~sqrt(2e-13) =
  // 4.5e-7 rad of merging; the snap moves the pose by ~1e-13 m (second order). Wide enough for
  // rounding at an exact singularity (~1e-15), narrow enough that a near-singular pose keeps
  // its two distinct branches. Wrist: |sin(theta5)| < kWristSingularTol (rad); the snap moves
  // the pose by < 1e-10 m / rad.
  static constexpr double kAcosSingularTol = 1e-13;
  static constexpr double kWristSingularTol = 1e-10;

  // Geometry and joint limits (rad); defaults: ur5_poe()'s geometry and ur5_spec()'s limits
  // (+-2 pi, elbow +-pi).
  Ur5Ik();
  Ur5Ik(const Ur5Geometry& geometry, const Vector6d& q_min_rad, const Vector6d& q_max_rad);

  // All branches for the flange pose X_base_tool0. Every angle is returned in the 2*pi
  // representation inside the limits that is closest to q_reference_rad (e.g. the current
  // joints), which also gives theta6 when the wrist is singular.
  Ur5IkResult solve(const Eigen::Isometry3d& X_base_tool0,
                    const Vector6d& q_reference_rad = Vector6d::Zero()) const;

  const Ur5Geometry& geometry() const { return geometry_; }

 private:
  Ur5Geometry geometry_;
  Vector6d q_min_rad_, q_max_rad_;
};

// The solution with the smallest Euclidean joint distance to q_current_rad (seed 1, 4.1: "the
// solution closest to the current position"); nullopt if there is none.
std::optional<Vector6d> closest_solution(const std::vector<Vector6d>& solutions,
                                         const Vector6d& q_current_rad);

}  // namespace testbed::kinematics
