// A delta-SPH solver for the weakly-compressible Taylor–Green vortex, dimensionless, on the
// periodic unit square (rho0 = 1, c0 = 1/Ma, nu = 1/Re).
//
//   continuity  d rho_i/dt = -rho_i <div u>_i + delta h c0 sum_j psi_ij . grad_i W_ij V_j
//                            + du_i . <grad rho>_i - c rho_i
//               <div u>_i  = tr(B_i^-1 sum_j u_ji (x) grad_i W_ij V_j),  B_i = sum_j grad_i W_ij
//               (x) r_ji (renormalised, the default; standard: sum_j u_ji . grad_i W_ij V_j)
//   momentum    d u_i/dt  = -(1/rho_i) B_i^-1 sum_j (p~_j - p~_i) grad_i W_ij V_j
//                            + (nu/rho_i) <lap u>_i + du_i . <grad u>_i,
//               <lap u>_i  = 2 L_i(h/sqrt2) / b1 - L_i(h) / b  (Richardson on Morris' Laplacian
//               L_i(h) = 2 sum_j u_ij (r_ij . grad_i W_ij(h)) / |r_ij|^2 V_j, b: its lattice
//               moment; moved particles: the fit of the gradient and the Hessian together on
//               each particle's own neighbourhood, exact for quadratics, laplacian_fit.hpp)
//               (consistent, the default; symmetric: -(1/rho_i) sum_j (p_i + p_j) grad W V_j)
//   position    d x_i/dt  = u_i + du_i   (du: the shifting velocity, held over a step)
//   state       p = c0^2 (rho - rho0),   V_j = m_j / rho_j (Eulerian particles: 1 / N^2, the
//               lattice's own area)
//
// p~ = p - a lap p with Brookshaw's Laplacian and a from the kernel's moments on the lattice,
// which cancels the O((kh)^2) smoothing error of the pressure gradient there; c removes the
// volume-weighted mean of d(ln rho)/dt, so that sum m/rho stays the domain's area (holdVolume).
// The viscous term is (mu/rho) lap u, the viscous form D of the WC-TGV. Morris' Laplacian rather
// than Monaghan's u_ji . r_ji / r^2 form: that one's integrand has a kink at r = 0, so its lattice
// sum is off by an orientation-dependent 4% (+3.8% on the vortex, -4% on an axis-aligned shear).
// Wendland C2 kernel, RK4 in time.
//
// delta-SPH: Antuono, Colagrossi, Marrone, Molteni, Comput. Phys. Commun. 181 (2010) 532;
// Antuono et al., Comput. Phys. Commun. 183 (2012) 2570. psi_ij is 2 (rho_j - rho_i) r_ji /
// |r_ji|^2 (Molteni & Colagrossi, Comput. Phys. Commun. 180 (2009) 861), minus
// (<grad rho>_i^L + <grad rho>_j^L) in Antuono's form with renormalised gradients. Viscous term:
// Morris, Fox, Zhu, J. Comput. Phys. 136 (1997) 214. Shifting in the time integration with its ALE
// terms: Sun, Colagrossi, Marrone, Antuono, Zhang, Comput. Methods Appl. Mech. Engrg. 348 (2019)
// 912 (consistent delta-plus-SPH). Renormalisation: Randles & Libersky (1996), Bonet & Lok (1999).
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

#include "scene/scene.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/pair_kernels.hpp"

namespace wctgv::sph {

struct Particles {
  std::vector<double> x, y, u, v, rho, m;
  std::size_t size() const { return x.size(); }
};

// Which implementation of the passes: `vector` (the neighbour list and the vectorised kernels
// of pair_kernels.hpp, the default) or `reference` (the cell list walked pair by pair, scalar:
// the engine the vector one is tested against, and the benchmark's baseline).
enum class Engine { Vector, Reference };

// Its members are defined along the solver's seams: solver.cpp (the lattice, its calibration,
// RK4 and the health check), stage.cpp (each stage's passes in their order, its fields and terms),
// reference_engine.cpp and vector_engine.cpp (each engine's walk over the pairs). The physics of a
// pair is written once, for both engines, in pair_physics.hpp.
class Solver {
 public:
  // Particles on the N x N lattice of the scene's mesh (cell centres), initial state from the
  // analytic solution (the scene's initial state), masses m = rho(0) dx^2.
  explicit Solver(const Scene& scene, Engine engine = Engine::Vector);

  // In the lattice's order (the vector engine keeps its own, the list's sorted one, inside).
  const Particles& particles() const;
  // Replaces the state (in the lattice's order, as particles() gives it) before the first step:
  // the stability harness's perturbed and disordered starts. UsageError after a step.
  void setState(const Particles& state);
  double time() const { return t_; }
  long steps() const { return steps_; }
  double timeStep() const { return dt_; }
  double smoothingLength() const { return kernel_.h(); }
  std::uint64_t pairInteractions() const { return pairs_; }  // within the kernel radius, so far
  long neighbourListBuilds() const { return list_.builds(); }
  // The solver's own arrays and neighbour list, for the benchmark's bytes per particle.
  std::size_t bytes() const;
  const char* instructionSet() const;  // of the vector engine's kernels

  // Advances to exactly tEnd (a whole number of steps of timeStep() from now; the scene's write
  // interval is one). NumericalError naming time, step and particle on NaN/Inf, a density
  // outside the band or a lost particle; the state before the failing step is kept.
  void advance(double tEnd, const std::function<void()>& onStep = {});

  // The derivatives at the current state (for tests): drho/dt, du/dt, dv/dt per particle.
  void derivatives(std::vector<double>& drho, std::vector<double>& du, std::vector<double>& dv);

 private:
  struct Rate {
    std::vector<double> x, y, u, v, rho;
  };
  // The right-hand side at s: the passes in their order (stage.cpp), each by the engine's walk
  // over the pairs (vector_engine.cpp, reference_engine.cpp) with the physics of
  // pair_physics.hpp, then the terms both add alike.
  void rates(const Particles& s, Rate& r);
  // What both engines do between their passes: the stage's m/rho and p (and the Eulerian
  // du = -u), and p~ = p - a lap p (and u~ = u - a lap u) once the Laplacians are known.
  void stageFields(const Particles& s);
  void deconvolve(const Particles& s);
  kernels::RateTerms rateTerms() const;
  kernels::Shifting shiftingTerms();
  kernels::Neighbours neighbours() const;  // the vector engine's list, for its kernels
  DensityDiffusion diffusion() const;      // None where delta is 0
  bool eulerian() const;
  bool shiftsNow(const Particles& s) const;
  // Each pass by each engine: the vector one's over its list (vectorList builds it when due, in
  // its sorted order), the reference one's over the cell list, pair by pair.
  void vectorList(const Particles& s);
  void vectorDensity(const Particles& s, const kernels::DensityOutputs& o);
  void vectorShifting(const Particles& s, const kernels::Shifting& shift);
  void vectorRates(const Particles& s, const kernels::RateTerms& t, Rate& r);
  kernels::Fields fields(const Particles& s) const;
  kernels::Scratch scratch(std::size_t n);
  void referenceDensity(const Particles& s, const kernels::DensityOutputs& o);
  void referenceShifting(const Particles& s, const kernels::Shifting& shift);
  void referenceRates(const Particles& s, const kernels::RateTerms& t, Rate& r);
  template <int Shift, bool Velocity, bool Moments, bool Fit>
  void referenceDensityFor(const Particles& s, const kernels::DensityOutputs& o);
  template <int Shift>
  void referenceShiftingFor(const Particles& s, const kernels::Shifting& shift);
  template <class Var>
  void referenceRatesFor(const Particles& s, const kernels::RateTerms& t, Rate& r);
  void holdVolume(const Particles& s, Rate& r) const;
  void check(const Particles& s, double t) const;
  // Puts every per-particle array that outlives a stage into the list's new order.
  void reorder(const std::vector<std::int32_t>& order);

  // The shifting velocity is at most U0 / 2 (Sun et al. 2019), in both engines.
  static constexpr double shiftBound = 0.5;
  // The neighbour list's skin: a particle moves at most ~1.5 U0 dt = 0.07 h a step, so the list
  // is rebuilt every one or two steps; a thinner skin leaves fewer particles beyond the radius in
  // the ranges, which saves more than the rebuilds cost (docs/performance.md).
  static constexpr double skinOverH = 0.125;

  Scene scene_;
  WendlandC2 kernel_;
  // The consistent pressure gradient's p~ = p - a c0^2 lap rho (deconvolution_ = a c0^2).
  double deconvolution_ = 0;
  // tr B of the lattice, for moved particles' own normalisations (kernels::RateTerms); 0 when
  // the particles stay on the lattice (Eulerian).
  double latticeTrace_ = 0;
  // Richardson's viscous Laplacian: the weights of t^3 (W_h) and t1^3 (W_{h/sqrt2}).
  double viscousWide_ = 0, viscousNarrow_ = 0;
  double viscousQuarter_ = 0;  // and t2^3 (W_{h/2}, t2 = 1 - q): the sixth-order filter's
  // Moved particles: the fit's kernel (fitWide_ t^3 + fitNarrow_ t1^3) and its moments per
  // particle (laplacian_fit.hpp; empty when Eulerian, or with no viscosity and no filter);
  // viscous*_ are then the filter's alone.
  double fitWide_ = 0, fitNarrow_ = 0;
  std::vector<double> fitMoments_;
  // Their factor (-2 nu), and whether the pass has the term: with the velocity filter its
  // coefficients are folded into the two weights and the factor is 1.
  double viscousFactor_ = 0;
  bool viscous_ = false;
  Engine engine_;
  kernels::Kernel pairKernel_{};  // the Wendland kernel's constants for the vector engine
  CellList cells_;
  NeighbourList list_;
  Particles p_;
  double t_ = 0, dt_ = 0, c0_ = 0, nu_ = 0;
  long steps_ = 0;
  std::uint64_t pairs_ = 0;
  Particles stage_, next_;
  Rate k_, acc_;
  std::vector<double> gradRhoX_, gradRhoY_;      // Antuono's renormalised density gradients
  std::vector<double> lapRho_;                   // Brookshaw's Laplacian, for p~
  std::vector<std::uint64_t> pairsPerParticle_;  // counted per particle: no reduction races
  std::vector<double> volume_, pressure_;        // m/rho and c0^2 (rho - 1) of the stage
  std::vector<double> shiftU_, shiftV_;          // the shifting velocity, fixed over a step
  // deconvolveAdvection: Brookshaw's lap u, lap v and u~ = u - a lap u, v~, for the ALE term.
  std::vector<double> lapU_, lapV_, tildeU_, tildeV_;
  // The vector engine's particle in slot k is the lattice's particle ids_[k]; particles() puts
  // them back in that order (out_), so files and metrics see one order whatever the engine.
  std::vector<std::int32_t> ids_;
  std::vector<double> scratch_;
  std::vector<double> renormalisation_;  // B per particle from the density-derivative pass
  std::vector<double> sums_;             // the half-pair passes' scratch (kernels::Scratch)
  mutable Particles out_;
};

}  // namespace wctgv::sph
