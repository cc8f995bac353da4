// The scene's initial state (wc or classic) for another code to start from, as a Frame that
// particles/writers.hpp writes: x, y, u, v, p, rho, mass, volume, h, at time 0.
//
// Particles (latticeState): the built-in SPH's own start, bit for bit (sph::Solver's lattice at
// the cell centres (i + 1/2) dx, the analytic fields there, m = rho dx^2, h = hOverDx / N, the
// solver's smoothing length). Their fields are the solution of viscous form D (nu lap u, the
// built-in SPH's term, sph::solutionParameters) whatever the scene's mesh solver: particle
// codes are measured against it. volume = mass / rho, the V_j = m_j / rho_j an SPH code sums with
// (dx^2 to an ulp; exactly what a reader gets dividing the two columns).
// Perturbed (ExportOptions::perturb = F > 0): each particle moved by a vector of components
// uniform in [-F dx, F dx), drawn from std::mt19937_64 (seed) as 53-bit fractions, so the same seed
// gives the same file on every platform; positions wrapped into [0, 1); the fields the solution
// at the moved positions; m = rho dx^2 (V = dx^2).
//
// Cells (meshState): the N x N cells of the scene's mesh in OpenFOAM's order (x fastest), at
// their centres, the fields sampled there (centre) or the exact cell averages (average): the
// values `wctgv init` writes into 0/ (Scene::solutionParameters, the scene's viscous form).
// volume = dx^2, mass = rho dx^2 (the exact mass of the cell for averages), h = dx (the width).
//
// Dimensionless, or with `dimensional` through the scene's Scales: x, y, h by L; u, v by U0;
// p = p_ref + rho0 U0^2 p; rho by rho0; mass by rho0 L^2 and volume by L^2 (per unit depth).
#pragma once

#include <cstdint>

#include "particles/frame.hpp"
#include "scene/scene.hpp"

namespace wctgv::particles {

struct ExportOptions {
  bool dimensional = false;
  double perturb = 0.0;  // F, in [0, 0.5): displacements up to F dx per component
  std::uint64_t seed = 1;
};

// UsageError naming --perturb when F is outside [0, 0.5) or not finite.
Frame latticeState(const Scene& scene, const ExportOptions& options);
Frame meshState(const Scene& scene, CellValue value, bool dimensional);

}  // namespace wctgv::particles
