#include "metrics/particle_vorticity.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"

namespace wctgv::metrics {

std::vector<double> particleVorticity(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& u, const std::vector<double>& v,
                                      double dx) {
  const double h = 1.5 * dx;
  using Matrix9 = Eigen::Matrix<double, 9, 9>;
  using Vector9 = Eigen::Matrix<double, 9, 1>;
  const sph::WendlandC2 kernel(h);
  sph::CellList cells(kernel.radius());
  cells.build(x, y);
  const double R2 = kernel.radius() * kernel.radius();
  std::vector<double> omega(x.size());
  cells.forEachParticle([&](std::size_t i) {
    // The basis in offsets scaled by h, so that the normal equations stay well conditioned;
    // the fit's first two coefficients are then h times the gradient.
    Matrix9 M = Matrix9::Zero();
    Vector9 bu = Vector9::Zero(), bv = Vector9::Zero();
    cells.forNeighbours(i, x, y, R2, [&](std::size_t j, double rx, double ry, double r2) {
      const double w = kernel.value(std::sqrt(r2));
      const double a = -rx / h, b = -ry / h;  // x_j - x_i
      Vector9 P;
      P << a, b, a * a, a * b, b * b, a * a * a, a * a * b, a * b * b, b * b * b;
      M.selfadjointView<Eigen::Upper>().rankUpdate(P, w);
      bu += (w * (u[j] - u[i])) * P;
      bv += (w * (v[j] - v[i])) * P;
    });
    const Eigen::LDLT<Matrix9, Eigen::Upper> fit(M);
    const auto pivots = fit.vectorD().cwiseAbs();
    if (fit.info() == Eigen::Success && pivots.minCoeff() > 1e-12 * pivots.maxCoeff()) {
      const Vector9 cu = fit.solve(bu), cv = fit.solve(bv);
      omega[i] = (cv(0) - cu(1)) / h;
    } else {
      const Eigen::Matrix2d L = M.topLeftCorner<2, 2>().selfadjointView<Eigen::Upper>();
      const Eigen::Vector2d gu = L.inverse() * bu.head<2>(), gv = L.inverse() * bv.head<2>();
      omega[i] = (gv(0) - gu(1)) / h;
    }
  });
  return omega;
}

}  // namespace wctgv::metrics
