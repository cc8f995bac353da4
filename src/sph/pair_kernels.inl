// The pair kernels' one source (pair_kernels.hpp), included by one file per instruction set with
// WCTGV_KERNEL_ISA naming its namespace; the vector width W follows from the instruction set the
// file is compiled for. Each particle's sums run over its ranges in the list's order, lane by lane,
// and the lanes are added in a fixed order at the end, so a result does not depend on the thread
// count; it does on W (the order of the partial sums), by round-off.
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sph/pair_kernels.hpp"
#include "sph/renormalisation.hpp"

namespace wctgv::sph::kernels::WCTGV_KERNEL_ISA {
namespace {

#if defined(__AVX512F__)
constexpr int W = 8;
#elif defined(__AVX__)
constexpr int W = 4;
#else
constexpr int W = 2;
#endif
typedef double vd __attribute__((vector_size(8 * W)));
typedef long long vl __attribute__((vector_size(8 * W)));

inline vd load(const double* p) {
  vd v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline vd splat(double a) {
  return vd{} + a;
}
inline vd vsqrt(vd a) {
#if defined(__AVX512F__)
  return _mm512_mask_sqrt_pd(a, 0xff, a);  // _mm512_sqrt_pd trips GCC 12 -Wmaybe-uninitialized
#elif defined(__AVX__)
  return _mm256_sqrt_pd(a);
#else
  return _mm_sqrt_pd(a);
#endif
}
inline vd positive(vd a) {
  return a > vd{} ? a : vd{};
}  // max(0, a)
inline double sum(vd a) {
  double s = a[0];
  for (int l = 1; l < W; ++l) s += a[l];
  return s;
}
// x_i - x_j on the unit torus, as selects rather than branches.
inline vd wrap(vd d) {
  d = d > splat(0.5) ? d - 1.0 : d;
  return d < splat(-0.5) ? d + 1.0 : d;
}

// Calls f(k, valid, xs, ys) for the W-lane windows over particle i's neighbour ranges: lanes k
// .. k + W - 1, of which `valid` are in the range and not yet seen, and (xs, ys) particle i's
// position less the range's periodic image offset. The window at a range's end is moved back to
// stay inside the arrays (n >= W; a scene has at least 16 particles), its lanes before the range's
// rest masked, so no array needs padding.
template <class F>
inline void forNeighbours(std::size_t i, std::size_t n, const Neighbours& nb, vd xi, vd yi, F&& f) {
  vl lane;
  for (int l = 0; l < W; ++l) lane[l] = l;
  const std::int32_t* range = nb.range + 3 * nb.stride * i;
  const auto last = static_cast<std::int32_t>(n) - W;
  for (std::int32_t r = 0; r < nb.count[i]; ++r) {
    const std::int32_t a = range[3 * r], b = range[3 * r + 1], image = range[3 * r + 2];
    const vd xs = xi - static_cast<double>(image % 3 - 1);
    const vd ys = yi - static_cast<double>(image / 3 - 1);
    for (std::int32_t k = a; k < b; k += W) {
      const std::int32_t window = std::min(k, last);
      const vl index = lane + static_cast<long long>(window);
      const vl valid = (index >= static_cast<long long>(k)) & (index < static_cast<long long>(b));
      f(static_cast<std::size_t>(window), valid, xs, ys);
    }
  }
}

// x_i - x_j: to the image that the list's range names (Images), else the nearest one.
template <bool Images>
inline vd delta(vd d) {
  if constexpr (Images)
    return d;
  else
    return wrap(d);
}

// GivenB: B comes from the density-derivative pass. With Antuono's diffusion the ALE term's
// density gradient is that pass's renormalised one too: fewer sums here, fewer registers spilled.
template <bool Viscous, DensityDiffusion Diffusion, bool Shifting, bool GivenB, bool Images>
void ratesFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
              const RateTerms& t, const Rates& out) {
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict u = s.u;
  const double* __restrict v = s.v;
  const double* __restrict rho = s.rho;
  const double* __restrict V = s.V;
  const double* __restrict P = s.P;
  const double* __restrict gX = t.gradRhoX;
  const double* __restrict gY = t.gradRhoY;
  const double R2 = w.R2, invH = w.invH, G = w.G, wide = t.viscousWide, narrow = t.viscousNarrow;
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double ui = u[i], vi = v[i], rhoi = rho[i];
    const vd xi = splat(x[i]), yi = splat(y[i]), uI = splat(ui), vI = splat(vi);
    const vd rhoI = splat(rhoi), pI = splat(t.ownPressure * P[i]);
    const vd gXi = splat(Diffusion == DensityDiffusion::Antuono ? gX[i] : 0.0);
    const vd gYi = splat(Diffusion == DensityDiffusion::Antuono ? gY[i] : 0.0);
    vd ax{}, ay{}, vx{}, vy{}, diff{}, grx{}, gry{};
    vd gux{}, guy{}, gvx{}, gvy{}, bxx{}, bxy{}, byy{};
    vl pairs{};
    forNeighbours(i, n, nb, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
      const vd Vj = valid ? load(V + j) : vd{};
      const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
      const vd r2 = dx * dx + dy * dy;
      const vd q = vsqrt(r2) * invH;
      const vd tw = positive(1.0 - 0.5 * q);
      const vd f = G * tw * tw * tw * Vj;
      const vd gx = dx * f, gy = dy * f;  // grad_i W_ij V_j
      const vd du = load(u + j) - uI, dv = load(v + j) - vI, drho = load(rho + j) - rhoI;
      gux += du * gx;
      guy += du * gy;
      gvx += dv * gx;
      gvy += dv * gy;
      if constexpr (!GivenB) {
        // B is symmetric: sum gx dy = sum gy dx.
        bxx -= gx * dx;
        bxy -= gx * dy;
        byy -= gy * dy;
      }
      if constexpr (Shifting && Diffusion != DensityDiffusion::Antuono) {
        grx += drho * gx;
        gry += drho * gy;
      }
      const vd pij = pI + load(P + j);
      ax -= pij * gx;
      ay -= pij * gy;
      if constexpr (Viscous) {
        const vd t1 = positive(1.0 - M_SQRT1_2 * q);
        const vd kv = (wide * tw * tw * tw + narrow * t1 * t1 * t1) * Vj;
        vx += du * kv;
        vy += dv * kv;
      }
      if constexpr (Diffusion == DensityDiffusion::MolteniColagrossi) {
        diff -= 2.0 * drho * f;
      } else if constexpr (Diffusion == DensityDiffusion::Antuono) {
        diff -= 2.0 * drho * f + (gXi + load(gX + j)) * gx + (gYi + load(gY + j)) * gy;
      }
      pairs -= valid & (r2 < splat(R2));  // true is -1
    });
    long long within = 0;
    for (int l = 0; l < W; ++l) within += pairs[l];
    out.pairs[i] = static_cast<std::uint64_t>(within - 1);  // less the particle itself
    VelocityGradient g;
    g.gux = sum(gux);
    g.guy = sum(guy);
    g.gvx = sum(gvx);
    g.gvy = sum(gvy);
    if constexpr (GivenB) {
      g.b = RenormalisationMatrix{t.b[3 * i], t.b[3 * i + 1], t.b[3 * i + 1], t.b[3 * i + 2]};
    } else {
      const double bXY = sum(bxy);
      g.b = RenormalisationMatrix{sum(bxx), bXY, bXY, sum(byy)};
    }
    const double div = t.renormalised ? g.divergence() : g.gux + g.gvy;
    double drhodt = -rhoi * div + t.diffusionCoefficient * sum(diff);
    double fx = sum(ax), fy = sum(ay);
    if (t.consistent) g.b.solve(fx, fy, fx, fy);
    double dudt = (fx + t.K * sum(vx)) / rhoi, dvdt = (fy + t.K * sum(vy)) / rhoi;
    double xdot = ui, ydot = vi;
    if constexpr (Shifting) {
      const double su = t.shiftU[i], sv = t.shiftV[i];
      double hx, hy;
      g.b.solve(g.gux, g.guy, hx, hy);
      dudt += su * hx + sv * hy;
      g.b.solve(g.gvx, g.gvy, hx, hy);
      dvdt += su * hx + sv * hy;
      if constexpr (Diffusion == DensityDiffusion::Antuono) {
        hx = gX[i];
        hy = gY[i];
      } else {
        g.b.solve(sum(grx), sum(gry), hx, hy);
      }
      drhodt += su * hx + sv * hy;
      xdot += su;
      ydot += sv;
    }
    out.rho[i] = drhodt;
    out.u[i] = dudt;
    out.v[i] = dvdt;
    out.x[i] = xdot;
    out.y[i] = ydot;
  }
}

template <bool Viscous, DensityDiffusion Diffusion, bool Images>
void ratesImages(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                 const RateTerms& t, const Rates& out) {
  if (t.shifting && t.b)
    ratesFor<Viscous, Diffusion, true, true, Images>(n, s, nb, w, t, out);
  else if (t.shifting)
    ratesFor<Viscous, Diffusion, true, false, Images>(n, s, nb, w, t, out);
  else if (t.b)
    ratesFor<Viscous, Diffusion, false, true, Images>(n, s, nb, w, t, out);
  else
    ratesFor<Viscous, Diffusion, false, false, Images>(n, s, nb, w, t, out);
}

template <bool Viscous, DensityDiffusion Diffusion>
void ratesShifting(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                   const RateTerms& t, const Rates& out) {
  if (nb.images)
    ratesImages<Viscous, Diffusion, true>(n, s, nb, w, t, out);
  else
    ratesImages<Viscous, Diffusion, false>(n, s, nb, w, t, out);
}

template <bool Viscous>
void ratesDiffusion(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                    const RateTerms& t, const Rates& out) {
  switch (t.diffusion) {
    case DensityDiffusion::None:
      return ratesShifting<Viscous, DensityDiffusion::None>(n, s, nb, w, t, out);
    case DensityDiffusion::MolteniColagrossi:
      return ratesShifting<Viscous, DensityDiffusion::MolteniColagrossi>(n, s, nb, w, t, out);
    case DensityDiffusion::Antuono:
      return ratesShifting<Viscous, DensityDiffusion::Antuono>(n, s, nb, w, t, out);
  }
}

void rates(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
           const RateTerms& t, const Rates& out) {
  if (t.viscous)
    ratesDiffusion<true>(n, s, nb, w, t, out);
  else
    ratesDiffusion<false>(n, s, nb, w, t, out);
}

// du = -C (sx, sy), at most `bound` long.
inline void shiftingVelocityOf(double sx, double sy, const Shifting& shift, std::size_t i) {
  double ux = -shift.C * sx, uy = -shift.C * sy;
  const double len = std::sqrt(ux * ux + uy * uy);
  if (len > shift.bound) {
    ux *= shift.bound / len;
    uy *= shift.bound / len;
  }
  shift.su[i] = ux;
  shift.sv[i] = uy;
}

// Shift: 0 none, 1 with e = 4 multiplied out, 2 with pow() (pow() per pair cost 16% of a run).
template <int Shift, bool Images>
void densityFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                double* gradX, double* gradY, double* lap, double* b, const Shifting* shift) {
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict rho = s.rho;
  const double* __restrict V = s.V;
  const double invH = w.invH, G = w.G;
  const double A = Shift ? w.A / shift->w0 : 0.0, R = Shift ? shift->R : 0.0;
  const double e = Shift ? shift->e : 0.0;
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const vd xi = splat(x[i]), yi = splat(y[i]), rhoi = splat(rho[i]);
    vd gx{}, gy{}, l{}, bxx{}, bxy{}, byy{}, sx{}, sy{};
    forNeighbours(i, n, nb, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
      const vd Vj = valid ? load(V + j) : vd{};
      const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
      const vd q = vsqrt(dx * dx + dy * dy) * invH;
      const vd tw = positive(1.0 - 0.5 * q);
      const vd f = G * tw * tw * tw * Vj;
      const vd wx = dx * f, wy = dy * f;
      const vd d = load(rho + j) - rhoi;
      bxx -= wx * dx;
      bxy -= wx * dy;
      byy -= wy * dy;
      gx += d * wx;
      gy += d * wy;
      l -= 2.0 * d * f;
      if constexpr (Shift > 0) {
        const vd t2 = tw * tw, ratio = A * t2 * t2 * (2.0 * q + 1.0), r2 = ratio * ratio;
        vd tensile = r2 * r2;
        if constexpr (Shift == 2)
          for (int k = 0; k < W; ++k) tensile[k] = std::pow(ratio[k], e);
        const vd fs = (1.0 + R * tensile) * f;
        sx += dx * fs;
        sy += dy * fs;
      }
    });
    if constexpr (Shift > 0) shiftingVelocityOf(sum(sx), sum(sy), *shift, i);
    const double bXX = sum(bxx), bXY = sum(bxy), bYY = sum(byy);
    if (gradX)
      RenormalisationMatrix{bXX, bXY, bXY, bYY}.solve(sum(gx), sum(gy), gradX[i], gradY[i]);
    if (lap) lap[i] = sum(l);
    if (b) {
      b[3 * i] = bXX;
      b[3 * i + 1] = bXY;
      b[3 * i + 2] = bYY;
    }
  }
}

void densityDerivatives(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                        double* gradX, double* gradY, double* lap, double* b,
                        const Shifting* shift) {
  const int kind = !shift ? 0 : shift->e == 4.0 ? 1 : 2;
  if (nb.images) {
    if (kind == 0) densityFor<0, true>(n, s, nb, w, gradX, gradY, lap, b, shift);
    if (kind == 1) densityFor<1, true>(n, s, nb, w, gradX, gradY, lap, b, shift);
    if (kind == 2) densityFor<2, true>(n, s, nb, w, gradX, gradY, lap, b, shift);
  } else {
    if (kind == 0) densityFor<0, false>(n, s, nb, w, gradX, gradY, lap, b, shift);
    if (kind == 1) densityFor<1, false>(n, s, nb, w, gradX, gradY, lap, b, shift);
    if (kind == 2) densityFor<2, false>(n, s, nb, w, gradX, gradY, lap, b, shift);
  }
}

template <bool Fourth, bool Images>
void shiftingFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w, double C,
                 double R, double e, double w0, double bound, double* su, double* sv) {
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict V = s.V;
  const double invH = w.invH, G = w.G, A = w.A / w0;
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const vd xi = splat(x[i]), yi = splat(y[i]);
    vd sx{}, sy{};
    forNeighbours(i, n, nb, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
      const vd Vj = valid ? load(V + j) : vd{};
      const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
      const vd q = vsqrt(dx * dx + dy * dy) * invH;
      const vd tw = positive(1.0 - 0.5 * q), t2 = tw * tw;
      const vd ratio = A * t2 * t2 * (2.0 * q + 1.0), r2 = ratio * ratio;
      vd tensile = r2 * r2;
      if constexpr (!Fourth)
        for (int k = 0; k < W; ++k) tensile[k] = std::pow(ratio[k], e);
      const vd f = (1.0 + R * tensile) * G * t2 * tw * Vj;
      sx += dx * f;
      sy += dy * f;
    });
    double ux = -C * sum(sx), uy = -C * sum(sy);
    const double len = std::sqrt(ux * ux + uy * uy);
    if (len > bound) {
      ux *= bound / len;
      uy *= bound / len;
    }
    su[i] = ux;
    sv[i] = uy;
  }
}

// n = 4 multiplied out: pow() per pair cost 16% of a run.
void shiftingVelocity(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                      double C, double R, double e, double w0, double bound, double* su,
                      double* sv) {
  if (e == 4.0 && nb.images)
    shiftingFor<true, true>(n, s, nb, w, C, R, e, w0, bound, su, sv);
  else if (e == 4.0)
    shiftingFor<true, false>(n, s, nb, w, C, R, e, w0, bound, su, sv);
  else if (nb.images)
    shiftingFor<false, true>(n, s, nb, w, C, R, e, w0, bound, su, sv);
  else
    shiftingFor<false, false>(n, s, nb, w, C, R, e, w0, bound, su, sv);
}

}  // namespace

Table table() {
#define WCTGV_STR2(s) #s
#define WCTGV_STR(s) WCTGV_STR2(s)
  return Table{WCTGV_STR(WCTGV_KERNEL_ISA), &rates, &densityDerivatives, &shiftingVelocity};
}

#ifdef WCTGV_KERNEL_SUPPORTED
bool supported() {
  return WCTGV_KERNEL_SUPPORTED;
}
#endif

}  // namespace wctgv::sph::kernels::WCTGV_KERNEL_ISA
