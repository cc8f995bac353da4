// A delta-SPH solver for the weakly-compressible Taylor–Green vortex, dimensionless, on the
// periodic unit square (rho0 = 1, c0 = 1/Ma, nu = 1/Re).
//
//   continuity  d rho_i/dt = -rho_i <div u>_i + delta h c0 sum_j psi_ij . grad_i W_ij V_j,
//               <div u>_i  = tr(B_i^-1 sum_j u_ji (x) grad_i W_ij V_j),  B_i = sum_j grad_i W_ij
//               (x) r_ji (renormalised, the default; standard: sum_j u_ji . grad_i W_ij V_j)
//   momentum    d u_i/dt  = -(1/rho_i) sum_j (p_i + p_j) grad_i W_ij V_j
//                            + K (rho0/rho_i) sum_j pi_ij grad_i W_ij V_j,  K = 2 (d + 2) nu
//   state       p = c0^2 (rho - rho0),   V_j = m_j / rho_j,   pi_ij = u_ji . r_ji / |r_ji|^2
//
// delta-SPH: Antuono, Colagrossi, Marrone, Molteni, Comput. Phys. Commun. 181 (2010) 532;
// Antuono et al., Comput. Phys. Commun. 183 (2012) 2570. psi_ij is 2 (rho_j - rho_i) r_ji /
// |r_ji|^2 (Molteni & Colagrossi, Comput. Phys. Commun. 180 (2009) 861), minus
// (<grad rho>_i^L + <grad rho>_j^L) in Antuono's form with renormalised gradients. The viscous
// term is Monaghan's (Rep. Prog. Phys. 68 (2005) 1703), whose coefficient K = 8 nu in 2D gives
// (mu/rho) lap u: the viscous form D of the WC-TGV. Wendland C2 kernel, RK4 in time. Optional
// particle shifting after each step after Sun, Colagrossi, Marrone, Zhang, J. Comput. Phys. 340
// (2017) 439 (delta-plus-SPH), without the ALE correction of the fields. The renormalisation
// matrix B is that of Randles & Libersky (1996) and Bonet & Lok (1999); used only in the
// divergence, the momentum equation keeps its exact conservation.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "scene/scene.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"

namespace wctgv::sph {

struct Particles {
  std::vector<double> x, y, u, v, rho, m;
  std::size_t size() const { return x.size(); }
};

class Solver {
 public:
  // Particles on the N x N lattice of the scene's mesh (cell centres), initial state from the
  // analytic solution (the scene's initial state), masses m = rho(0) dx^2.
  explicit Solver(const Scene& scene);

  const Particles& particles() const { return p_; }
  double time() const { return t_; }
  long steps() const { return steps_; }
  double timeStep() const { return dt_; }
  double smoothingLength() const { return kernel_.h(); }
  std::uint64_t pairInteractions() const { return pairs_; }  // within the kernel radius, so far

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
  void rates(const Particles& s, Rate& r);
  template <bool Renormalised>
  void dispatch(bool viscous, DensityDiffusion d, const Particles& s, Rate& r);
  template <bool Viscous, DensityDiffusion Diffusion, bool Renormalised>
  void pairLoop(const Particles& s, Rate& r);
  void densityGradients(const Particles& s);
  void shift();
  void check(const Particles& s, double t) const;

  Scene scene_;
  WendlandC2 kernel_;
  CellList cells_;
  Particles p_;
  double t_ = 0, dt_ = 0, c0_ = 0, nu_ = 0;
  long steps_ = 0;
  std::uint64_t pairs_ = 0;
  Particles stage_, next_;
  Rate k_, acc_;
  std::vector<double> gradRhoX_, gradRhoY_;      // Antuono's renormalised density gradients
  std::vector<std::uint64_t> pairsPerParticle_;  // counted per particle: no reduction races
  std::vector<double> volume_, pressure_;        // m/rho and c0^2 (rho - 1) of the stage
};

}  // namespace wctgv::sph
