// The physics of one pair of particles, written once for both engines: what each pass adds to
// particle i's sums and, for the vector engine's half-pair passes, to its partner j's. The lane
// type is a template parameter, through a `Lanes` class that gives it (`L`) with max(0, a) and a
// lane-wise pow: double in the reference engine (one pair at a time, reference_engine.cpp), W
// lanes of partners in the vector engine (pair_kernels.inl). Each engine keeps only its walk over
// the pairs; the formulas are here, and what the passes do with the sums is in rate_finish.hpp.
//
// A pass hands each pair to a function below with particle i's values (`Self`, the same for all
// its pairs), a `Partner` whose methods load j's (only those the terms need: an array that a
// scene does not have is null), x_i - x_j, q = |x_i - x_j| / h (at least 2 where the pair is not
// one: every weight is then zero), and a `Sink` with i(k, a) (i's slot k += a) and j(k, a) (j's
// slot k += a, or nothing where each particle sums all its pairs itself).
//
// The pair functions are inlined always: they are the neighbour loops' bodies, which GCC found
// too large to inline by itself (a call per window made the vector engine 1.3x slower). Every
// function is `static`: the vector engine's copies are compiled for their own instruction
// sets (pair_kernels_*.cpp) and must not be merged with the baseline ones (rate_finish.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "sph/laplacian_fit.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/rate_finish.hpp"
#include "sph/renormalisation.hpp"

namespace wctgv::sph::physics {

// Which terms a rates pass sums: template parameters, so that a scene pays nothing for the terms
// it does not have and each combination is its own loop.
template <int Viscous, DensityDiffusion Diffusion, bool Shifting, bool GivenB, bool Tilde,
          bool Moved>
struct RateVariant {
  // 0 none, 1 the two Laplacians' kernels, 2 the sixth-order filter's third one too. On moved
  // particles these kernels are the filter's alone, and the viscous term is the fit's.
  static constexpr int viscous = Viscous;
  static constexpr DensityDiffusion diffusion = Diffusion;
  static constexpr bool antuono = Diffusion == DensityDiffusion::Antuono;
  // With Antuono's diffusion the ALE term's density gradient is the density pass's renormalised
  // one: fewer sums here, fewer registers spilled.
  static constexpr bool ownGradient = Shifting && !antuono;
  // B from the density pass (RateTerms::b), not summed here; the same sums in the same order.
  static constexpr bool givenB = GivenB;
  // The ALE term's velocity gradient is of u~ = u - a lap u (RateTerms::tildeU), its own sums.
  static constexpr bool tilde = Tilde;
  // Moved particles (RateTerms::latticeTrace): the fit's five sums per velocity component
  // (laplacian_fit.hpp, with RateTerms::fitMoments), and the filter's first and second moments.
  static constexpr bool fit = Moved;
  static constexpr bool moments = Moved && Viscous > 0;
};

template <int Viscous, DensityDiffusion Diffusion, class F>
static inline void withRateFlags(const kernels::RateTerms& t, F&& f) {
  // Moved particles' fit (and the filter's moments): never with tildeU (Eulerian).
  if (t.latticeTrace > 0 && t.fitMoments) {
    if (t.shifting && t.b) return f(RateVariant<Viscous, Diffusion, true, true, false, true>{});
    if (t.shifting) return f(RateVariant<Viscous, Diffusion, true, false, false, true>{});
    if (t.b) return f(RateVariant<Viscous, Diffusion, false, true, false, true>{});
    return f(RateVariant<Viscous, Diffusion, false, false, false, true>{});
  }
  if (t.shifting && t.tildeU && t.b)
    return f(RateVariant<Viscous, Diffusion, true, true, true, false>{});
  if (t.shifting && t.tildeU) return f(RateVariant<Viscous, Diffusion, true, false, true, false>{});
  if (t.shifting && t.b) return f(RateVariant<Viscous, Diffusion, true, true, false, false>{});
  if (t.shifting) return f(RateVariant<Viscous, Diffusion, true, false, false, false>{});
  if (t.b) return f(RateVariant<Viscous, Diffusion, false, true, false, false>{});
  f(RateVariant<Viscous, Diffusion, false, false, false, false>{});
}

template <int Viscous, class F>
static inline void withRateDiffusion(const kernels::RateTerms& t, F&& f) {
  switch (t.diffusion) {
    case DensityDiffusion::None:
      return withRateFlags<Viscous, DensityDiffusion::None>(t, f);
    case DensityDiffusion::MolteniColagrossi:
      return withRateFlags<Viscous, DensityDiffusion::MolteniColagrossi>(t, f);
    case DensityDiffusion::Antuono:
      return withRateFlags<Viscous, DensityDiffusion::Antuono>(t, f);
  }
}

// Calls f(RateVariant<...>{}) with the terms of t.
template <class F>
static inline void withRateVariant(const kernels::RateTerms& t, F&& f) {
  if (t.viscous && t.viscousQuarter != 0)
    withRateDiffusion<2>(t, f);
  else if (t.viscous)
    withRateDiffusion<1>(t, f);
  else
    withRateDiffusion<0>(t, f);
}

// The rates pass's slots, summed per particle over its pairs.
enum RateSlot {
  AX,
  AY,
  GUX,
  GUY,
  GVX,
  GVY,
  VX,
  VY,
  DIFF,
  GRX,
  GRY,
  RBXX,
  RBXY,
  RBYY,
  TUX,
  TUY,
  TVX,
  TVY,
  VMX,  // the filter's moments: (x_i - x_j) kv V and its products (moved particles)
  VMY,
  VQXX,
  VQXY,
  VQYY,
  LX,  // the fit's sums: u_ji k V, u_ji F (dx^2 - dy^2) V, u_ji F dx dy V, and v's
  LY,
  LAU,
  LBU,
  LAV,
  LBV,
  rateSlots
};
static_assert(rateSlots <= kernels::scratchSlots);

// The rates pass's constants, held by value in the pass (a struct read through a pointer would be
// reloaded after every store to the vector engine's scratch, which might alias it).
struct RateConstants {
  double G, wide, narrow, quarter, own, fitWide, fitNarrow;
  RateConstants(const kernels::Kernel& w, const kernels::RateTerms& t)
      : G(w.G),
        wide(t.viscousWide),
        narrow(t.viscousNarrow),
        quarter(t.viscousQuarter),
        own(t.ownPressure),
        fitWide(t.fitWide),
        fitNarrow(t.fitNarrow) {}
};

// Particle i's values in the rates pass: own p_i is ownPressure p_i; gX, gY: Antuono's <grad
// rho>_i; tu, tv: u~_i.
template <class L>
struct RateSelf {
  L u, v, rho, p, V, gX, gY, tu, tv;
};

// The fit's test function k (laplacian_fit.hpp), Richardson's wide t^3 + narrow t1^3 (t1 = 1 -
// q / sqrt 2): the density pass's moments and the rates pass's sums must take the same one.
template <class Lanes>
[[gnu::always_inline]] static inline typename Lanes::L fitKernel(double wide, double narrow,
                                                                 typename Lanes::L t3,
                                                                 typename Lanes::L q) {
  using L = typename Lanes::L;
  const L t1 = Lanes::positive(1.0 - M_SQRT1_2 * q);
  return wide * t3 + narrow * t1 * t1 * t1;
}

template <class Lanes, class Var, class Partner, class Sink>
[[gnu::always_inline]] static inline void ratePair(const RateConstants& c,
                                                   const RateSelf<typename Lanes::L>& i,
                                                   const Partner& j, typename Lanes::L dx,
                                                   typename Lanes::L dy, typename Lanes::L q,
                                                   Sink& s) {
  using L = typename Lanes::L;
  const L tw = Lanes::positive(1.0 - 0.5 * q), t3 = tw * tw * tw;
  const L F = c.G * t3;
  const L gx = dx * F, gy = dy * F;  // grad_i W_ij
  const L Vj = j.V();
  const L gxj = gx * Vj, gyj = gy * Vj, gxi = gx * i.V, gyi = gy * i.V;
  const L du = j.u() - i.u, dv = j.v() - i.v;
  s.i(GUX, du * gxj);
  s.i(GUY, du * gyj);
  s.i(GVX, dv * gxj);
  s.i(GVY, dv * gyj);
  s.j(GUX, du * gxi);  // (u_i - u_j) grad_j W_ji: the same sign
  s.j(GUY, du * gyi);
  s.j(GVX, dv * gxi);
  s.j(GVY, dv * gyi);
  if constexpr (Var::tilde) {
    const L dtu = j.tu() - i.tu, dtv = j.tv() - i.tv;
    s.i(TUX, dtu * gxj);
    s.i(TUY, dtu * gyj);
    s.i(TVX, dtv * gxj);
    s.i(TVY, dtv * gyj);
    s.j(TUX, dtu * gxi);
    s.j(TUY, dtu * gyi);
    s.j(TVX, dtv * gxi);
    s.j(TVY, dtv * gyi);
  }
  if constexpr (!Var::givenB) {
    // B is symmetric: sum gx dy = sum gy dx; and the same for j (r_ij grad_j W_ji).
    s.i(RBXX, -(gxj * dx));
    s.i(RBXY, -(gxj * dy));
    s.i(RBYY, -(gyj * dy));
    s.j(RBXX, -(gxi * dx));
    s.j(RBXY, -(gxi * dy));
    s.j(RBYY, -(gyi * dy));
  }
  if constexpr (Var::ownGradient || Var::diffusion != DensityDiffusion::None) {
    const L drho = j.rho() - i.rho;
    if constexpr (Var::ownGradient) {
      s.i(GRX, drho * gxj);
      s.i(GRY, drho * gyj);
      s.j(GRX, drho * gxi);
      s.j(GRY, drho * gyi);
    }
    if constexpr (Var::diffusion != DensityDiffusion::None) {
      // psi_ij . grad W: 2 rho_ji r_ij . grad W / r^2 (r_ji . r_ij = -r^2), less Antuono's
      // (<grad rho>_i + <grad rho>_j) . grad W.
      L d = 2.0 * drho * F;
      if constexpr (Var::antuono) d += (i.gX + j.gX()) * gx + (i.gY + j.gY()) * gy;
      s.i(DIFF, -(d * Vj));
      s.j(DIFF, d * i.V);  // antisymmetric
    }
  }
  // p_ij = own p_i + p_j; j's is own p_ij, with grad_j W_ji = -grad_i W_ij.
  const L pij = i.p + j.P(), pji = c.own * pij;
  s.i(AX, -(pij * gxj));
  s.i(AY, -(pij * gyj));
  s.j(AX, pji * gxi);
  s.j(AY, pji * gyi);
  if constexpr (Var::viscous > 0) {
    // Richardson's Laplacian (and the filter): wide t^3 + narrow t1^3 (+ quarter t2^3).
    const L t1 = Lanes::positive(1.0 - M_SQRT1_2 * q);
    L kv = c.wide * t3 + c.narrow * t1 * t1 * t1;
    if constexpr (Var::viscous == 2) {
      const L t2 = Lanes::positive(1.0 - q);
      kv += c.quarter * t2 * t2 * t2;
    }
    const L kvj = kv * Vj, kvi = kv * i.V;
    s.i(VX, du * kvj);
    s.i(VY, dv * kvj);
    s.j(VX, -(du * kvi));  // antisymmetric
    s.j(VY, -(dv * kvi));
    if constexpr (Var::moments) {
      s.i(VMX, dx * kvj);
      s.i(VMY, dy * kvj);
      s.j(VMX, -(dx * kvi));  // antisymmetric
      s.j(VMY, -(dy * kvi));
      const L xx = dx * dx, xy = dx * dy, yy = dy * dy;
      s.i(VQXX, xx * kvj);
      s.i(VQXY, xy * kvj);
      s.i(VQYY, yy * kvj);
      s.j(VQXX, xx * kvi);  // symmetric
      s.j(VQXY, xy * kvi);
      s.j(VQYY, yy * kvi);
    }
  }
  if constexpr (Var::fit) {
    // The fit's test functions k, F (dx^2 - dy^2), F dx dy are even in x_i - x_j: j's sums of
    // u_ij are the negatives'.
    const L k = fitKernel<Lanes>(c.fitWide, c.fitNarrow, t3, q);
    const L kj = k * Vj, ki = k * i.V;
    s.i(LX, du * kj);
    s.i(LY, dv * kj);
    s.j(LX, -(du * ki));
    s.j(LY, -(dv * ki));
    const L a = dx * dx - dy * dy, b = dx * dy;
    const L Fj = F * Vj, Fi = F * i.V;
    const L uj = du * Fj, vj = dv * Fj, ui = du * Fi, vi = dv * Fi;
    s.i(LAU, uj * a);
    s.i(LBU, uj * b);
    s.i(LAV, vj * a);
    s.i(LBV, vj * b);
    s.j(LAU, -(ui * a));
    s.j(LBU, -(ui * b));
    s.j(LAV, -(vi * a));
    s.j(LBV, -(vi * b));
  }
}

// Particle i's rates from its totals: take(k) gives slot k's (each slot the variant sums, once).
// Renormalised: t.renormalised, a template parameter so that a finishing loop is one loop per
// value (finishRates).
template <class Var, bool Renormalised, class Take>
static inline ParticleRate finishRatePair(const kernels::RateTerms& t, std::size_t i, double ui,
                                          double vi, double rhoi, Take&& take) {
  RateSums r;
  r.g.gux = take(GUX);
  r.g.guy = take(GUY);
  r.g.gvx = take(GVX);
  r.g.gvy = take(GVY);
  if constexpr (Var::givenB) {
    r.g.b = RenormalisationMatrix{t.b[3 * i], t.b[3 * i + 1], t.b[3 * i + 1], t.b[3 * i + 2]};
  } else {
    const double bXX = take(RBXX), bXY = take(RBXY);
    r.g.b = RenormalisationMatrix{bXX, bXY, bXY, take(RBYY)};
  }
  r.ax = take(AX);
  r.ay = take(AY);
  if constexpr (Var::viscous > 0) {
    r.vx = take(VX);
    r.vy = take(VY);
  }
  if constexpr (Var::moments) {
    r.mx = take(VMX);
    r.my = take(VMY);
    r.qxx = take(VQXX);
    r.qxy = take(VQXY);
    r.qyy = take(VQYY);
  }
  if constexpr (Var::fit) {
    r.lu[0] = r.g.gux;
    r.lu[1] = r.g.guy;
    r.lu[2] = take(LX);
    r.lu[3] = take(LAU);
    r.lu[4] = take(LBU);
    r.lv[0] = r.g.gvx;
    r.lv[1] = r.g.gvy;
    r.lv[2] = take(LY);
    r.lv[3] = take(LAV);
    r.lv[4] = take(LBV);
  }
  if constexpr (Var::diffusion != DensityDiffusion::None) r.diff = take(DIFF);
  if constexpr (Var::ownGradient) {
    r.grx = take(GRX);
    r.gry = take(GRY);
  }
  if constexpr (Var::tilde) {
    r.aux = take(TUX);
    r.auy = take(TUY);
    r.avx = take(TVX);
    r.avy = take(TVY);
  } else {
    r.aux = r.g.gux;
    r.auy = r.g.guy;
    r.avx = r.g.gvx;
    r.avy = r.g.gvy;
  }
  const double* gX = Var::antuono ? t.gradRhoX : nullptr;
  const double* gY = Var::antuono ? t.gradRhoY : nullptr;
  return finishRates<Renormalised, Var::moments, Var::fit>(r, t, i, ui, vi, rhoi, gX, gY);
}

// The density-derivative pass's slots.
// K1X .. F4YYYY: the viscous fit's moments (fit::Moments, in its order).
enum DensitySlot {
  BXX,
  BXY,
  BYY,
  GX,
  GY,
  LAP,
  SX,
  SY,
  LAPU,
  LAPV,
  MX,
  MY,
  K1X,
  K1Y,
  K2XX,
  K2XY,
  K2YY,
  F3XXX,
  F3XXY,
  F3XYY,
  F3YYY,
  F4XXXX,
  F4XXXY,
  F4XXYY,
  F4XYYY,
  F4YYYY,
  densitySlots
};
static_assert(densitySlots <= kernels::scratchSlots);

// The shifting's weight 1 + R (W_ij / w0)^e: A is the kernel's A / w0, e = 4 multiplied out
// (Shift 1) or by pow() (Shift 2; pow() per pair cost 16% of a run).
template <class Lanes, int Shift>
[[gnu::always_inline]] static inline typename Lanes::L shiftingWeight(typename Lanes::L q,
                                                                      typename Lanes::L tw,
                                                                      double A, double R,
                                                                      double e) {
  using L = typename Lanes::L;
  const L t2 = tw * tw, ratio = A * t2 * t2 * (2.0 * q + 1.0), r2 = ratio * ratio;
  L tensile = r2 * r2;
  if constexpr (Shift == 2) tensile = Lanes::power(ratio, e);
  return 1.0 + R * tensile;
}

struct DensityConstants {
  double G, A, R, e;  // the kernel's G, and the shifting's A / w0, R and e (Shifting)
  double fitWide = 0, fitNarrow = 0;  // the viscous fit's kernel (Fit)
};

template <class L>
struct DensitySelf {
  L rho, V, u, v;
};

// Shift: 0 none, else shiftingWeight's. Velocity: lap u and lap v too. Moments: the first moment,
// for lap rho on moved particles (latticeTrace). Fit: the viscous fit's moments.
template <class Lanes, int Shift, bool Velocity, bool Moments, bool Fit, class Partner, class Sink>
[[gnu::always_inline]] static inline void densityPair(const DensityConstants& c,
                                                      const DensitySelf<typename Lanes::L>& i,
                                                      const Partner& j, typename Lanes::L dx,
                                                      typename Lanes::L dy, typename Lanes::L q,
                                                      Sink& s) {
  using L = typename Lanes::L;
  const L tw = Lanes::positive(1.0 - 0.5 * q);
  const L F = c.G * tw * tw * tw;
  const L Vj = j.V();
  const L fj = F * Vj, fi = F * i.V;
  const L wxj = dx * fj, wyj = dy * fj, wxi = dx * fi, wyi = dy * fi;  // grad_i W_ij V_j
  const L d = j.rho() - i.rho;
  // B and the gradient have j's terms of the same sign, the Laplacian the opposite.
  s.i(BXX, -(wxj * dx));
  s.i(BXY, -(wxj * dy));
  s.i(BYY, -(wyj * dy));
  s.j(BXX, -(wxi * dx));
  s.j(BXY, -(wxi * dy));
  s.j(BYY, -(wyi * dy));
  s.i(GX, d * wxj);
  s.i(GY, d * wyj);
  s.j(GX, d * wxi);
  s.j(GY, d * wyi);
  // Brookshaw: 2 sum (rho_i - rho_j) r_ij . grad W / r^2 V_j.
  const L d2 = 2.0 * d;
  s.i(LAP, -(d2 * fj));
  s.j(LAP, d2 * fi);
  if constexpr (Moments) {
    s.i(MX, wxj);
    s.i(MY, wyj);
    s.j(MX, -wxi);  // antisymmetric
    s.j(MY, -wyi);
  }
  if constexpr (Velocity) {
    const L du2 = 2.0 * (j.u() - i.u), dv2 = 2.0 * (j.v() - i.v);
    s.i(LAPU, -(du2 * fj));
    s.j(LAPU, du2 * fi);
    s.i(LAPV, -(dv2 * fj));
    s.j(LAPV, dv2 * fi);
  }
  if constexpr (Shift > 0) {
    const L w = shiftingWeight<Lanes, Shift>(q, tw, c.A, c.R, c.e);
    s.i(SX, w * wxj);
    s.i(SY, w * wyj);
    s.j(SX, -(w * wxi));  // antisymmetric
    s.j(SY, -(w * wyi));
  }
  if constexpr (Fit) {
    // Odd orders change sign from j's side (x_j - x_i), even ones do not.
    const L k = fitKernel<Lanes>(c.fitWide, c.fitNarrow, tw * tw * tw, q);
    const L kj = k * Vj, ki = k * i.V;
    const L xx = dx * dx, xy = dx * dy, yy = dy * dy;
    s.i(K1X, kj * dx);
    s.i(K1Y, kj * dy);
    s.j(K1X, -(ki * dx));
    s.j(K1Y, -(ki * dy));
    s.i(K2XX, kj * xx);
    s.i(K2XY, kj * xy);
    s.i(K2YY, kj * yy);
    s.j(K2XX, ki * xx);
    s.j(K2XY, ki * xy);
    s.j(K2YY, ki * yy);
    // grad_i W_ij V_j = (wxj, wyj) = F d V_j.
    s.i(F3XXX, wxj * xx);
    s.i(F3XXY, wxj * xy);
    s.i(F3XYY, wxj * yy);
    s.i(F3YYY, wyj * yy);
    s.j(F3XXX, -(wxi * xx));
    s.j(F3XXY, -(wxi * xy));
    s.j(F3XYY, -(wxi * yy));
    s.j(F3YYY, -(wyi * yy));
    const L fxxj = fj * xx, fyyj = fj * yy, fxxi = fi * xx, fyyi = fi * yy;
    s.i(F4XXXX, fxxj * xx);
    s.i(F4XXXY, fxxj * xy);
    s.i(F4XXYY, fxxj * yy);
    s.i(F4XYYY, fyyj * xy);
    s.i(F4YYYY, fyyj * yy);
    s.j(F4XXXX, fxxi * xx);
    s.j(F4XXXY, fxxi * xy);
    s.j(F4XXYY, fxxi * yy);
    s.j(F4XYYY, fyyi * xy);
    s.j(F4YYYY, fyyi * yy);
  }
}

// The shifting velocity's sums alone, where no density pass runs: each particle sums all its
// pairs itself (into SX, SY), with densityPair's arithmetic.
template <class Lanes, int Shift, class Partner, class Sink>
[[gnu::always_inline]] static inline void shiftingPair(const DensityConstants& c, const Partner& j,
                                                       typename Lanes::L dx, typename Lanes::L dy,
                                                       typename Lanes::L q, Sink& s) {
  using L = typename Lanes::L;
  const L tw = Lanes::positive(1.0 - 0.5 * q);
  const L fj = c.G * tw * tw * tw * j.V();
  const L w = shiftingWeight<Lanes, Shift>(q, tw, c.A, c.R, c.e);
  s.i(SX, w * (dx * fj));
  s.i(SY, w * (dy * fj));
}

// du = -C (sx, sy), at most `bound` long (Sun et al. 2019: U0 / 2).
static inline void shiftingVelocityOf(double sx, double sy, const kernels::Shifting& shift,
                                      std::size_t i) {
  double ux = -shift.C * sx, uy = -shift.C * sy;
  const double len = std::sqrt(ux * ux + uy * uy);
  if (len > shift.bound) {
    ux *= shift.bound / len;
    uy *= shift.bound / len;
  }
  shift.su[i] = ux;
  shift.sv[i] = uy;
}

// Particle i's outputs from its totals: take(k) gives slot k's (each slot the pass sums, once).
template <int Shift, bool Velocity, bool Moments, bool Fit, class Take>
static inline void finishDensityPair(const kernels::DensityOutputs& o, std::size_t i, Take&& take) {
  if constexpr (Shift > 0) {
    const double sX = take(SX);
    shiftingVelocityOf(sX, take(SY), *o.shift, i);
  }
  const double bXX = take(BXX), bXY = take(BXY), bYY = take(BYY);
  const double gX = take(GX), gY = take(GY);
  double lp = take(LAP);
  const RenormalisationMatrix B{bXX, bXY, bXY, bYY};
  // <grad rho>^L = B^-1 sum (rho_j - rho_i) grad W V_j: exact for linear fields.
  if (o.gradX) B.solve(gX, gY, o.gradX[i], o.gradY[i]);
  if constexpr (Moments) {
    const double mX = take(MX), mY = take(MY);
    lp = particleLaplacian(lp, B, gX, gY, mX, mY, o.latticeTrace);
  }
  if (o.lap) o.lap[i] = lp;
  if constexpr (Velocity) {
    o.lapU[i] = take(LAPU);
    o.lapV[i] = take(LAPV);
  }
  if (o.b) {
    o.b[3 * i] = bXX;
    o.b[3 * i + 1] = bXY;
    o.b[3 * i + 2] = bYY;
  }
  if constexpr (Fit) {
    static_assert(F4YYYY - K1X + 1 == fit::momentCount, "the slots in fit::Moments' order");
    double* m = o.fit->moments + fit::momentCount * i;
    for (int k = 0; k < fit::momentCount; ++k) m[k] = take(K1X + k);
  }
}

// Calls f(std::integral_constant<int, Shift>, Velocity, Moments, Fit as bool constants) for the
// density pass's outputs.
template <class F>
static inline void withDensityVariant(const kernels::DensityOutputs& o, F&& f) {
  using Yes = std::true_type;
  using No = std::false_type;
  const int shift = !o.shift ? 0 : o.shift->e == 4.0 ? 1 : 2;
  auto kind = [&](auto velocity, auto moments, auto fit) {
    if (shift == 0) f(std::integral_constant<int, 0>{}, velocity, moments, fit);
    if (shift == 1) f(std::integral_constant<int, 1>{}, velocity, moments, fit);
    if (shift == 2) f(std::integral_constant<int, 2>{}, velocity, moments, fit);
  };
  // Moved particles' lap rho and viscous fit: never with lap u (deconvolveAdvection is Eulerian
  // only).
  const bool moved = o.latticeTrace > 0;
  if (moved && o.lap && o.fit)
    kind(No{}, Yes{}, Yes{});
  else if (moved && o.lap)
    kind(No{}, Yes{}, No{});
  else if (o.fit)
    kind(No{}, No{}, Yes{});
  else if (o.lapU)
    kind(Yes{}, No{}, No{});
  else
    kind(No{}, No{}, No{});
}

}  // namespace wctgv::sph::physics
