// The end of a rates pass, shared by both engines: from particle i's pair sums to its
// drho/dt, du/dt, dv/dt and dx/dt (solver.hpp's equations). Each engine sums in its own order
// (the reference pair by pair over the cell list, the vector one in lanes and half pairs) and
// hands the sums here.
#pragma once

#include "sph/pair_kernels.hpp"
#include "sph/renormalisation.hpp"

namespace wctgv::sph {

// Particle i's sums over its neighbours j, grad W = grad_i W_ij, V = V_j.
struct RateSums {
  VelocityGradient g;       // sum u_ji (x) grad W V and B
  double ax = 0, ay = 0;    // -sum p_ij grad W V (p_ij: p_i + p_j or p_j - p_i)
  double vx = 0, vy = 0;    // the viscous sums (with the filter's weights folded in)
  double diff = 0;          // the density diffusion's sum
  double grx = 0, gry = 0;  // sum rho_ji grad W V, the ALE term's (unless given)
  // The ALE term's velocity sums: g's u_ji (x) grad W V or, with t.tildeU, u~_ji's.
  double aux = 0, auy = 0, avx = 0, avy = 0;
  double mx = 0, my = 0;  // the viscous sums' first moment sum (x_i - x_j) kv V (t.latticeTrace)
  // The viscous fit's five sums of u_ji and of v_ji (laplacian_fit.hpp; t.laplacianWeights).
  double lu[5] = {}, lv[5] = {};
};

// The filter's sums (vx, vy) of moved particles on their own neighbourhood: u_ji less its linear
// part r_ji . <grad u>_i, so that a linear field gives zero whatever the particles' arrangement
// (the lattice's symmetry gave it before), and scaled by the second moment's tr B, which on the
// lattice is latticeTrace. (The filter's kernel has no second moment on the lattice, so it cannot
// be normalised by its own, as the viscous fit is.) `static` as finishRates below.
static inline void particleMoments(const RateSums& s, double latticeTrace, double& vx, double& vy) {
  const VelocityGradient& g = s.g;
  double ux, uy, wx, wy;
  g.b.solve(g.gux, g.guy, ux, uy);
  g.b.solve(g.gvx, g.gvy, wx, wy);
  const double scale = latticeTrace / (g.b.xx + g.b.yy);
  vx = (s.vx + ux * s.mx + uy * s.my) * scale;
  vy = (s.vy + wx * s.mx + wy * s.my) * scale;
}

// Brookshaw's Laplacian lap = -2 sum f_ji F V of moved particles on their own neighbourhood:
// f_ji less r_ji . <grad f>_i (<grad f> = B^-1 (gX, gY), the renormalised gradient of the same
// pass; m = sum (x_i - x_j) F V the first moment), scaled by latticeTrace / tr B.
static inline double particleLaplacian(double lap, const RenormalisationMatrix& b, double gX,
                                       double gY, double mX, double mY, double latticeTrace) {
  double fx, fy;
  b.solve(gX, gY, fx, fy);
  return (lap - 2.0 * (fx * mX + fy * mY)) * latticeTrace / (b.xx + b.yy);
}

struct ParticleRate {
  double rho, u, v, x, y;
};

// gradRhoX, gradRhoY: the ALE term's <grad rho>_i already renormalised (Antuono's), or null:
// then B^-1 (grx, gry). Renormalised: t.renormalised, a template parameter so that the vector
// engine's finishing loop is one loop per value (as GCC unswitched it before). `static`: the vector
// engine's copies are compiled for their own instruction sets (pair_kernels_*.cpp) and must not be
// merged with the baseline one. Moments: moved particles' viscous sums (particleMoments), a
// template parameter too, so that the Eulerian loop is the code it was (GCC contracts the
// vector engine's arithmetic into FMAs by the shape of the whole loop: a run-time branch moved
// the Eulerian results by round-off).
template <bool Renormalised, bool Moments = false, bool Fit = false>
static inline ParticleRate finishRates(const RateSums& s, const kernels::RateTerms& t,
                                       std::size_t i, double ui, double vi, double rhoi,
                                       const double* gradRhoX, const double* gradRhoY) {
  const VelocityGradient& g = s.g;
  const double div = Renormalised ? g.divergence() : g.gux + g.gvy;
  double drhodt = -rhoi * div + t.diffusionCoefficient * s.diff;
  double fx = s.ax, fy = s.ay;
  // -B^-1 sum (p~_j - p~_i) grad W V_j: exact for linear p on any particle distribution.
  if (t.consistent) g.b.solve(fx, fy, fx, fy);
  double vx = s.vx, vy = s.vy;
  if constexpr (Moments) particleMoments(s, t.latticeTrace, vx, vy);
  double dudt, dvdt;
  if constexpr (Fit) {
    const double* w = t.laplacianWeights + 5 * i;
    double lapU = 0, lapV = 0;
    for (int k = 0; k < 5; ++k) {
      lapU += w[k] * s.lu[k];
      lapV += w[k] * s.lv[k];
    }
    dudt = (fx + t.K * vx + t.nu * lapU) / rhoi;
    dvdt = (fy + t.K * vy + t.nu * lapV) / rhoi;
  } else {
    dudt = (fx + t.K * vx) / rhoi;
    dvdt = (fy + t.K * vy) / rhoi;
  }
  double xdot = ui, ydot = vi;
  if (t.shifting) {
    // The particle moves with u + du; each field f it carries changes by du . grad f on top of
    // its Lagrangian rate (the ALE terms), with renormalised gradients.
    const double su = t.shiftU[i], sv = t.shiftV[i];
    double hx, hy;
    g.b.solve(s.aux, s.auy, hx, hy);
    dudt += su * hx + sv * hy;
    g.b.solve(s.avx, s.avy, hx, hy);
    dvdt += su * hx + sv * hy;
    if (gradRhoX) {
      hx = gradRhoX[i];
      hy = gradRhoY[i];
    } else {
      g.b.solve(s.grx, s.gry, hx, hy);
    }
    drhodt += su * hx + sv * hy;
    xdot += su;
    ydot += sv;
  }
  return {drhodt, dudt, dvdt, xdot, ydot};
}

}  // namespace wctgv::sph
