// The vorticity a measure takes from particles: a weighted least-squares fit of a cubic to the
// velocity differences over each particle's kernel support (moving least squares), so that the
// operator is exact for cubic fields and, on a symmetric neighbourhood, errs at O((kh)^4). The
// renormalised SPH curl it replaces erred at O((kh)^2): 1.7% of the field on the 64^2 lattice at
// h = 2.5 dx before a single step, which the vorticity error then reported as the solver's.
#pragma once

#include <vector>

namespace wctgv::metrics {

// dv/dx - du/dy at each particle (unit torus) whose mean spacing is dx, fitted over 3 dx
// (Wendland C2 weights of h = 1.5 dx, ~28 neighbours for the 9 coefficients): a smaller support
// than the solver's 2h errs less (measured on the exact field at 64^2: 1.1e-5 against 8.5e-5
// over 2 x 2.5 dx) for a third of the pairs. Where a particle's neighbours cannot fix a cubic,
// its gradient is the renormalised (linear) one.
std::vector<double> particleVorticity(const std::vector<double>& x, const std::vector<double>& y,
                                      const std::vector<double>& u, const std::vector<double>& v,
                                      double dx);

}  // namespace wctgv::metrics
