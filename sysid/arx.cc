#include "sysid/arx.h"

#include <stdexcept>

#include <Eigen/QR>

namespace testbed::sysid {

ArxEstimator::ArxEstimator(ModelOrders orders) : orders_(orders) {
  if (orders_.nc != 0) throw std::invalid_argument("ARX has no C polynomial: nc must be 0");
  if (orders_.na < 0 || orders_.nb < 0 || orders_.nk < 0) {
    throw std::invalid_argument("ARX orders must be >= 0");
  }
}

void ArxEstimator::build_regression(const IoData& data, Eigen::MatrixXd& phi,
                                    Eigen::VectorXd& target) const {
  if (data.u.size() != data.y.size()) throw std::invalid_argument("u and y lengths differ");
  const Eigen::Index start = orders_.startup_samples();
  const Eigen::Index rows = data.y.size() - start;
  if (rows <= orders_.parameter_count()) {
    throw std::invalid_argument("too few samples for the ARX orders");
  }
  phi.resize(rows, orders_.parameter_count());
  target = data.y.tail(rows);
  for (int i = 1; i <= orders_.na; ++i) phi.col(i - 1) = -data.y.segment(start - i, rows);
  for (int j = 0; j < orders_.nb; ++j) {
    phi.col(orders_.na + j) = data.u.segment(start - orders_.nk - j, rows);
  }
}

PolynomialModel ArxEstimator::fit(const IoData& data) const {
  Eigen::MatrixXd phi;
  Eigen::VectorXd target;
  build_regression(data, phi, target);
  const Eigen::VectorXd theta = phi.colPivHouseholderQr().solve(target);
  PolynomialModel model = PolynomialModel::from_parameters(orders_, theta, data.sample_time_s);
  model.set_noise_variance((target - phi * theta).squaredNorm() / static_cast<double>(phi.rows()));
  return model;
}

}  // namespace testbed::sysid
