// The parameters of the delta-SPH solver, each with its default and why. They live in the
// `sph { ... }` sub-dictionary of system/wctgvDict, which `wctgv init` writes with the defaults;
// the reader rejects unknown keys. A new parameter is a member here and its line in sphFields()
// (sph_params.cpp): wctgvDict, its reader, range check and a study's columns follow from it.
#pragma once

#include <string>
#include <vector>

#include "scene/field.hpp"

namespace wctgv {

enum class DensityDiffusion {
  None,               // delta = 0: plain weakly-compressible SPH
  MolteniColagrossi,  // psi_ij = 2 (rho_j - rho_i) r_ji / |r_ji|^2 (Molteni & Colagrossi 2009)
  Antuono,            // ... minus (<grad rho>_i^L + <grad rho>_j^L) . r_ji (Antuono et al. 2010)
};

// The velocity divergence of the continuity equation.
enum class Continuity {
  Standard,      // sum_j (u_j - u_i) . grad_i W_ij V_j (Monaghan 1992)
  Renormalised,  // trace(B_i^-1 sum_j (u_j - u_i) (x) grad_i W_ij V_j), exact for linear u
};

const char* toString(DensityDiffusion d);
const char* toString(Continuity c);
Continuity parseContinuity(const std::string& text, const std::string& what);
DensityDiffusion parseDensityDiffusion(const std::string& text, const std::string& what);

struct SphParams {
  // delta of the density-diffusion term delta h c0 sum psi_ij . grad W V_j: 0.1 is the value of
  // Antuono et al. 2010, large enough to damp the spurious pressure noise, small enough that its
  // O(h^2) dissipation stays below the viscous one at Re = 100.
  double delta = 0.1;
  DensityDiffusion diffusion = DensityDiffusion::MolteniColagrossi;
  // Renormalised by default: on the lattice that the vortex shears, the standard divergence is
  // not zero for the (linear, divergence-free) local strain, so the particles' total volume
  // drifts and the mean pressure with it; the renormalised one is exact for linear u, at a few
  // flops a pair (measurements: README, `wctgv sph`).
  Continuity continuity = Continuity::Renormalised;
  // Smoothing length over particle spacing; the kernel reaches 2h. 2 gives ~50 neighbours.
  double hOverDx = 2.0;
  // Acoustic Courant number of RK4, dt = courant h / (c0 + U0); the viscous limit
  // dt <= 0.125 h^2 / nu applies too.
  double courant = 0.5;
  // Particle shifting (delta-plus-SPH, Sun et al. 2017): off by default, for long inviscid runs.
  bool shifting = false;
  double shiftR = 0.2;  // the tensile-instability term 1 + R (W / W(dx))^n
  double shiftN = 4.0;
  // Stop when |rho - 1| exceeds this (dimensionless): a sane band for Ma <= 0.3.
  double densityBand = 0.5;

  void validate() const;  // InvalidParameter naming the key (sph.delta, ...)
};

// Every parameter, in wctgvDict's order.
const std::vector<Field<SphParams>>& sphFields();

}  // namespace wctgv
