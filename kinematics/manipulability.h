#pragma once
// Distance-to-singularity measures of a Jacobian. For a 6 x 6 Jacobian |det J| (= Yoshikawa)
// is the same for the spatial, body and geometric forms (they differ by a unit-determinant
// adjoint); the smallest singular value is not (the adjoint mixes m and rad), so compare
// values from the same form only.
#include <Eigen/Core>

namespace testbed::kinematics {

// Yoshikawa's manipulability sqrt(det(J J^T)) for an m x n Jacobian. Computed as the product
// of the m singular values (equal, and never NaN from a slightly negative rounded det);
// 0 if m > n (J J^T is rank deficient).
double yoshikawa_manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J);

// det(J) of a square Jacobian (the seed's singularity test, |det J| < threshold). Throws
// std::invalid_argument if J is not square.
double jacobian_determinant(const Eigen::Ref<const Eigen::MatrixXd>& J);

// Smallest singular value of J (of min(m, n) values): the joint-to-task gain in the worst
// direction, 0 at a singularity.
double smallest_singular_value(const Eigen::Ref<const Eigen::MatrixXd>& J);

}  // namespace testbed::kinematics
