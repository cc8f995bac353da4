#include "metrics/convergence.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace wctgv::metrics {

double observedOrder(const std::vector<double>& h, const std::vector<double>& error) {
  std::vector<std::size_t> use;
  for (std::size_t i = 0; i < h.size() && i < error.size(); ++i)
    if (h[i] > 0 && error[i] > 0 && std::isfinite(error[i])) use.push_back(i);
  if (use.size() < 2) return NAN;
  Eigen::MatrixXd A(static_cast<Eigen::Index>(use.size()), 2);
  Eigen::VectorXd b(static_cast<Eigen::Index>(use.size()));
  for (std::size_t r = 0; r < use.size(); ++r) {
    const auto i = static_cast<Eigen::Index>(r);
    A(i, 0) = 1.0;
    A(i, 1) = std::log(h[use[r]]);
    b(i) = std::log(error[use[r]]);
  }
  const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
  return x(1);
}

}  // namespace wctgv::metrics
