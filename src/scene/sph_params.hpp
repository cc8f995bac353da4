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

// The velocity filter's operator, named by how its damping of a resolved mode goes with k.
enum class FilterOrder {
  Fourth,  // L_h/b - L_{h/sqrt2}/b1: O(h^3 k^4) on the vortex
  Sixth,   // L_h/b + a_n L_{h/sqrt2}/b1 + a_q L_{h/2}/b2, a_n, a_q cancelling k^4 too: O(h^5 k^6)
};
const char* toString(FilterOrder o);
FilterOrder parseFilterOrder(const std::string& text, const std::string& what);

// The pressure gradient of the momentum equation.
enum class PressureGradient {
  Symmetric,   // sum (p_i + p_j) grad W V_j: conserves momentum exactly, O((kh)^2) smoothing error
  Consistent,  // B^-1 sum (p~_j - p~_i) grad W V_j, p~ = p - a lap p: O((kh)^4) on the lattice
};

// How the particles move; each motion is a scheme of its own (sphPreset).
enum class ParticleMotion {
  Lagrangian,  // with u + du (du: the shifting velocity, when `shifting` is on)
  Eulerian,    // not at all: du = -u, every field changes by its Lagrangian rate - u . grad f
};

const char* toString(DensityDiffusion d);
const char* toString(ParticleMotion m);
ParticleMotion parseParticleMotion(const std::string& text, const std::string& what);
const char* toString(Continuity c);
const char* toString(PressureGradient k);
PressureGradient parsePressureGradient(const std::string& text, const std::string& what);
Continuity parseContinuity(const std::string& text, const std::string& what);
DensityDiffusion parseDensityDiffusion(const std::string& text, const std::string& what);

struct SphParams {
  // delta of the density-diffusion term delta h c0 sum psi_ij . grad W V_j: 0.1 is the value of
  // Antuono et al. 2010, large enough to damp the spurious pressure noise, small enough that its
  // O(h^2) dissipation stays below the viscous one at Re = 100.
  double delta = 0.1;
  // Antuono's form: Molteni-Colagrossi's term is a Laplacian of the smooth density at O(h^0), a
  // pressure diffusion delta h c0 lap p that radiates sound from t = 0; Antuono's subtracts it,
  // leaving O(h^2). Its gradient pass is the one the consistent pressure gradient needs anyway.
  DensityDiffusion diffusion = DensityDiffusion::Antuono;
  // Renormalised by default: on the lattice that the vortex shears, the standard divergence is
  // not zero for the (linear, divergence-free) local strain, so the particles' total volume
  // drifts and the mean pressure with it; the renormalised one is exact for linear u, at a few
  // flops a pair (measurements: docs/sph.md).
  Continuity continuity = Continuity::Renormalised;
  // Smoothing length over particle spacing; the kernel reaches 2h (~80 neighbours at 2.5). 2.5
  // rather than 2: where the vortex stretches the lattice the sums over 2h stay resolved; at
  // 100^2, Re 100, t = 1 the kinetic-energy error is -0.27% against +0.63% at 2, for 1.25x the
  // work (1.56x the pairs, 0.8x the steps).
  double hOverDx = 2.5;
  // Acoustic Courant number of RK4, dt = courant h / (c0 + U0); the viscous limit
  // dt <= 0.125 h^2 / nu applies too.
  double courant = 0.5;
  // Consistent: the symmetric sum's O((kh)^2) smoothing error of grad p shifts the discrete
  // equilibrium of the initial state, and its p_i sum grad W V_j term turns the particle
  // rearrangements at the hyperbolic points into pressure spikes there (docs/sph.md). The
  // difference form is exact for linear p but conserves momentum only to O(h^4) on the lattice.
  PressureGradient pressureGradient = PressureGradient::Consistent;
  // The consistent gradient's deconvolved pressure p~ = p - a lap p (off: p~ = p, the O((kh)^2)
  // smoothing error back): a switch for measuring what it does (docs/sph.md, stability).
  bool deconvolution = true;
  // Pin the particles' volume sum(m/rho) to the domain's: it sets the mean pressure,
  // (1 - volume) / eps, which the non-conservative divergence and ALE terms let drift.
  bool holdVolume = true;
  // Particle shifting (delta-plus-SPH, Sun et al. 2019): the shifting velocity
  // du_i = -shiftStrength h U0 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j moves the particles
  // with u + du, and the fields follow with du . grad (consistent, ALE). On by default: without
  // it the lattice that the vortex stretches at its hyperbolic points breaks up by t ~ 0.2.
  // The strength 16 (8x Sun et al.'s 2) kept the stretched lattice regular enough there before
  // the moved particles' fit; the Lagrangian preset takes 8 (sphPreset).
  bool shifting = true;
  // Eulerian: the particles stay on the lattice and the ALE terms of the shifting carry the
  // fields (du = -u at every stage, so dx/dt = u + du = 0 exactly). On the lattice every sum is
  // mirror-symmetric, so the flow's symmetry breaks only by round-off and nothing amplifies it;
  // Lagrangian particles rearrange where the vortex compresses the lattice at its hyperbolic
  // points, each choice of the rearrangement a symmetry-breaking saddle (docs/sph.md,
  // stability): Eulerian by default since issue 23. `shifting` and its parameters apply to
  // Lagrangian motion only.
  ParticleMotion motion = ParticleMotion::Eulerian;
  // beta of the velocity filter beta U0 h F u in the momentum, F filterOrder's operator (fourth:
  // -(L_h / b - L_{h/sqrt2} / b1), the difference of the viscous term's two Morris Laplacians,
  // O(h^2 k^4) on the vortex, ~7/h^2 at the particle scale). Eulerian particles need it: without
  // it the centred advection's particle-scale modes grow (~6 per unit time at 64^2) until the run
  // stops at t ~ 6. 0.2 with the sixth-order operator: ke -0.86% at t = 10 (64^2, inviscid).
  double filter = 0.2;
  // The filter's operator. Sixth: a third Morris Laplacian (W_{h/2}) in the same pair sum, the
  // three weighted so that the lattice's k^2 and k^4 terms cancel; for the same damping of the
  // particle-scale modes it damps the resolved vortex far less (docs/sph.md, stability).
  FilterOrder filterOrder = FilterOrder::Sixth;
  // The ALE term's velocity gradient taken of u~ = u - a lap u, deconvolved like the pressure
  // (lap u in the density-derivative pass, the u~ sums in the rates pass): with Eulerian particles
  // the renormalised gradient's O((kh)^2) smoothing error in u . grad u, against the deconvolved
  // grad p, moves the pressure to another discrete balance (docs/sph.md, stability).
  bool deconvolveAdvection = true;
  double shiftStrength = 16.0;
  double shiftR = 0.2;  // the tensile-instability term 1 + R (W / W(dx))^n
  double shiftN = 4.0;
  // Stop when |rho - 1| exceeds this (dimensionless): a sane band for Ma <= 0.3.
  double densityBand = 0.5;
  // A disordered start: each particle displaced from its lattice site by up to disorder dx in x
  // and y (uniform, from `seed`), the initial state taken there. The benchmark allows any regular
  // distribution, and other codes start from relaxed, not lattice, ones.
  double disorder = 0.0;
  int seed = 1;

  void validate() const;  // InvalidParameter naming the key (sph.delta, ...)
};

// The scheme each motion selects: every key of the sph block that is not given takes its
// preset's value (docs/sph.md, Options). Eulerian: the defaults above. Lagrangian: the same
// operators taken on each particle's own neighbourhood, the shifting on, no deconvolveAdvection.
SphParams sphPreset(ParticleMotion motion);
// Empty when `key` (of the sph block) means something for `motion`; else why not, one line.
std::string sphKeyIgnored(const std::string& key, ParticleMotion motion);
// "eulerian" or "lagrangian": how results name the scheme ("sph (lagrangian)").
std::string sphScheme(const SphParams& p);

// Every parameter, in wctgvDict's order: `motion` first, as it selects the others' defaults.
const std::vector<Field<SphParams>>& sphFields();

}  // namespace wctgv
