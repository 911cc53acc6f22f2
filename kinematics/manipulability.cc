#include "kinematics/manipulability.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <stdexcept>

namespace testbed::kinematics {

double yoshikawa_manipulability(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  if (J.rows() > J.cols()) return 0.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  return svd.singularValues().prod();
}

double jacobian_determinant(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  if (J.rows() != J.cols()) {
    throw std::invalid_argument("jacobian_determinant: the Jacobian is not square");
  }
  return J.determinant();
}

double smallest_singular_value(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J);
  return svd.singularValues().minCoeff();
}

}  // namespace testbed::kinematics
