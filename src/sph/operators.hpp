// SPH operators for measuring what the solver computed (not used in its time loop).
#pragma once

#include <vector>

namespace wctgv::sph {

// The vorticity dv/dx - du/dy at each particle from the renormalised velocity gradient
// (renormalisation.hpp), Wendland C2 of smoothing length h on the unit torus.
std::vector<double> vorticity(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& u, const std::vector<double>& v,
                              const std::vector<double>& volume, double h);

}  // namespace wctgv::sph
