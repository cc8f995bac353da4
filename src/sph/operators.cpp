#include "sph/operators.hpp"

#include <cmath>

#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/renormalisation.hpp"

namespace wctgv::sph {

std::vector<double> vorticity(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& u, const std::vector<double>& v,
                              const std::vector<double>& volume, double h) {
  const WendlandC2 kernel(h);
  CellList cells(kernel.radius());
  cells.build(x, y);
  const double R2 = kernel.radius() * kernel.radius();
  std::vector<double> omega(x.size());
  cells.forEachParticle([&](std::size_t i) {
    VelocityGradient gradient;
    cells.forNeighbours(i, x, y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      const double f = kernel.gradientOverR(std::sqrt(r2)) * volume[j];
      gradient.add(u[j] - u[i], v[j] - v[i], dx * f, dy * f, dx, dy);
    });
    omega[i] = gradient.curl();
  });
  return omega;
}

}  // namespace wctgv::sph
