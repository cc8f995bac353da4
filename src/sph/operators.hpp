// SPH operators for measuring what the solver computed (not used in its time loop).
#pragma once

#include <vector>

namespace wctgv::sph {

// The vorticity dv/dx - du/dy at each particle by the renormalised SPH gradient
// grad f_i = B_i^-1 sum_j (f_j - f_i) grad_i W_ij V_j, B_i = sum_j grad_i W_ij (x) r_ji, exact for
// linear fields on any distribution (Randles & Libersky 1996); Wendland C2 of smoothing length h
// on the unit torus.
std::vector<double> vorticity(const std::vector<double>& x, const std::vector<double>& y,
                              const std::vector<double>& u, const std::vector<double>& v,
                              const std::vector<double>& volume, double h);

}  // namespace wctgv::sph
