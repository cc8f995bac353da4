#include "metrics/convergence.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "core/time.hpp"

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

std::optional<std::size_t> atAnotherTime(const std::vector<MeshErrors>& meshes) {
  for (std::size_t i = 1; i < meshes.size(); ++i)
    if (!sameTime(meshes[i].time, meshes[0].time)) return i;
  return std::nullopt;
}

std::vector<NormOrder> observedOrders(const std::vector<MeshErrors>& meshes,
                                      const std::vector<const Column*>& norms) {
  std::vector<NormOrder> orders;
  std::vector<double> h;
  for (const MeshErrors& m : meshes) h.push_back(1.0 / m.cells);
  for (std::size_t k = 0; k < norms.size(); ++k) {
    NormOrder o{norms[k], {}, NAN};
    for (const MeshErrors& m : meshes) o.errors.push_back(std::abs(m.errors[k]));
    // A mesh with no error, or none measured, says nothing about the slope of the others.
    if (std::all_of(o.errors.begin(), o.errors.end(),
                    [](double e) { return e > 0 && std::isfinite(e); }))
      o.order = observedOrder(h, o.errors);
    orders.push_back(std::move(o));
  }
  return orders;
}

}  // namespace wctgv::metrics
