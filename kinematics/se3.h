#pragma once
// Rigid-body helpers on SO(3) and SE(3) (Murray, Li and Sastry conventions).
//
// A twist is xi = [v; w] (linear part first, like the rows of DhChain::tool_jacobian): v in m
// (or m/s), w in rad (or rad/s). For a revolute joint with unit axis w through point q,
// xi = [-w x q; w]. exp(xi^) of a twist in frame A maps frame-A coordinates after the motion to
// frame-A coordinates before it, so g_base_tool(theta) = exp(xi^ theta) g_base_tool(0).
#include <Eigen/Geometry>

namespace testbed::kinematics {

// Same aliases as kinematics/dh_chain.h (a typedef may be redeclared to the same type).
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// w^: the skew matrix with hat(w) * x == w.cross(x).
Eigen::Matrix3d hat(const Eigen::Vector3d& w);

// Inverse of hat. Reads only the skew part, so a slightly non-skew input (e.g. a finite
// difference) gives the vector of its skew-symmetric projection.
Eigen::Vector3d vee(const Eigen::Matrix3d& W);

// xi^ = [hat(w) v; 0 0] for xi = [v; w].
Eigen::Matrix4d hat(const Vector6d& xi);

// Inverse of the twist hat: [top-right column; vee(top-left 3x3)].
Vector6d vee(const Eigen::Matrix4d& Xi);

// Rodrigues: exp(hat(w_rad)) for any rotation vector (angle = |w_rad|, any magnitude).
// Uses Taylor series below 1e-4 rad so the result stays orthonormal to rounding near zero.
Eigen::Matrix3d so3_exp(const Eigen::Vector3d& w_rad);

// Rotation vector of R with angle in [0, pi]. Accurate near 0 (Taylor series) and near pi
// (axis from the symmetric part, sign from the skew part); at exactly pi either sign is valid.
Eigen::Vector3d so3_log(const Eigen::Matrix3d& R);

// exp(xi^) for xi = [v; w] (already multiplied by the joint value if it is a joint twist).
Eigen::Isometry3d se3_exp(const Vector6d& xi);

// Twist xi with se3_exp(xi) == X and |w| in [0, pi].
Vector6d se3_log(const Eigen::Isometry3d& X);

// Adjoint of X_a_b = (R, p): maps a twist in frame b to the same twist in frame a,
// Ad = [R, hat(p) R; 0, R] for [v; w] ordering.
Matrix6d adjoint(const Eigen::Isometry3d& X_a_b);

// Body-frame error twist log(X_base_cur^-1 X_base_des): the twist, in the current tool frame,
// that moves the current pose onto the desired one in unit time. This is the error the
// resolved-rate and Jacobian-transpose controllers of the seed drive to zero.
Vector6d body_error_twist(const Eigen::Isometry3d& X_base_cur, const Eigen::Isometry3d& X_base_des);

}  // namespace testbed::kinematics
