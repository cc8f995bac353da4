// The end of a rates pass, shared by both engines: from particle i's pair sums to its
// drho/dt, du/dt, dv/dt and dx/dt (solver.hpp's equations). Each engine sums in its own order
// (the reference pair by pair over the cell list, the vector one in lanes and half pairs) and
// hands the sums here.
#pragma once

#include <cmath>
#include <cstring>

#include "sph/laplacian_fit.hpp"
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
  // Moved particles (t.latticeTrace): the filter's moments sum (x_i - x_j) kv V and sum
  // (x_i - x_j)^2 kv V (xx, xy, yy), and the fit's five sums of u_ji and of v_ji
  // (laplacian_fit.hpp, t.fitMoments).
  double mx = 0, my = 0, qxx = 0, qxy = 0, qyy = 0;
  double lu[5] = {}, lv[5] = {};
};

// Moved particles' viscous and filter terms from the fit (laplacian_fit.hpp): c = M^-1 S of u
// and v, the Laplacian c_3, and the filter's sums less the fitted quadratic's (zero on any
// quadratic field, as the lattice's vanishing moments make the filter there), scaled by the
// lattice's tr B over the particle's (the filter's kernel has no second moment on the lattice to
// be normalised by). `static` as finishRates below.
template <bool Filter>
static inline void fittedTerms(const RateSums& s, const kernels::RateTerms& t, std::size_t i,
                               double& lapU, double& lapV, double& vx, double& vy) {
  fit::Moments m;
  std::memcpy(&m, t.fitMoments + fit::momentCount * i, sizeof m);
  double cu[5], cv[5];
  if (!fit::coefficients(m, s.g.b, t.fitH, s.lu, s.lv, cu, cv)) {
    // Too few neighbours to fit a quadratic: NaN rates, which the step's check reports with the
    // particle, its position and the time.
    lapU = lapV = vx = vy = std::nan("");
    return;
  }
  lapU = cu[2];
  lapV = cv[2];
  if constexpr (Filter) {
    // sum (c . P) kv V, P = (-dx, -dy, r^2 / 4, (dx^2 - dy^2) / 4, dx dy).
    const double trace = 0.25 * (s.qxx + s.qyy), difference = 0.25 * (s.qxx - s.qyy);
    auto quadratic = [&](const double* c) {
      return -c[0] * s.mx - c[1] * s.my + c[2] * trace + c[3] * difference + c[4] * s.qxy;
    };
    const double scale = t.latticeTrace / (s.g.b.xx + s.g.b.yy);
    vx = (s.vx - quadratic(cu)) * scale;
    vy = (s.vy - quadratic(cv)) * scale;
  }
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
// merged with the baseline one. Fit: moved particles' viscous and filter terms (fittedTerms;
// Moments: with the filter), template parameters too, so that the Eulerian loop is the code it
// was (GCC contracts the vector engine's arithmetic into FMAs by the shape of the whole loop: a
// run-time branch moved the Eulerian results by round-off).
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
  double dudt, dvdt;
  if constexpr (Fit) {
    double lapU, lapV;
    fittedTerms<Moments>(s, t, i, lapU, lapV, vx, vy);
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
