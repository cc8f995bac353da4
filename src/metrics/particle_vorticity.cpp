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
    // The normal equations' upper triangle summed in plain arrays (twice as fast as Eigen's
    // rankUpdate at this size), then handed to Eigen to solve.
    double m[45] = {}, su[9] = {}, sv[9] = {};
    cells.forNeighbours(i, x, y, R2, [&](std::size_t j, double rx, double ry, double r2) {
      const double w = kernel.value(std::sqrt(r2));
      const double a = -rx / h, b = -ry / h;  // x_j - x_i
      const double P[9] = {a, b, a * a, a * b, b * b, a * a * a, a * a * b, a * b * b, b * b * b};
      const double du = u[j] - u[i], dv = v[j] - v[i];
      int k = 0;
      for (int r = 0; r < 9; ++r) {
        const double wp = w * P[r];
        su[r] += wp * du;
        sv[r] += wp * dv;
        for (int c = r; c < 9; ++c) m[k++] += wp * P[c];
      }
    });
    Matrix9 M;
    Vector9 bu, bv;
    for (int r = 0, k = 0; r < 9; ++r) {
      bu(r) = su[r];
      bv(r) = sv[r];
      for (int c = r; c < 9; ++c) M(r, c) = m[k++];
    }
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
