#include "sph/operators.hpp"

#include <cmath>

#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"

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
    double gux = 0, guy = 0, gvx = 0, gvy = 0, bxx = 0, bxy = 0, byx = 0, byy = 0;
    cells.forNeighbours(i, x, y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      const double f = kernel.gradientOverR(std::sqrt(r2)) * volume[j];
      const double gx = dx * f, gy = dy * f;  // grad_i W_ij V_j
      const double du = u[j] - u[i], dv = v[j] - v[i];
      gux += du * gx;
      guy += du * gy;
      gvx += dv * gx;
      gvy += dv * gy;
      bxx -= gx * dx;
      bxy -= gx * dy;
      byx -= gy * dx;
      byy -= gy * dy;
    });
    // B^-1 = [byy -bxy; -byx bxx] / det.
    const double det = bxx * byy - bxy * byx;
    omega[i] = ((byy * gvx - bxy * gvy) - (-byx * gux + bxx * guy)) / det;
  });
  return omega;
}

}  // namespace wctgv::sph
