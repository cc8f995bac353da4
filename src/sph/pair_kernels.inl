// The pair kernels' one source (pair_kernels.hpp), included by one file per instruction set with
// WCTGV_KERNEL_ISA naming its namespace. Each particle's sums run over its neighbour list in the
// list's order, so a result does not depend on the thread count; it does on the vector width
// (the order of the partial sums), by round-off.
#include <algorithm>
#include <cmath>

#include "sph/pair_kernels.hpp"
#include "sph/renormalisation.hpp"

namespace wctgv::sph::kernels::WCTGV_KERNEL_ISA {
namespace {

// x_i - x_j on the unit torus, as selects rather than branches.
inline double wrap(double d) {
  d = d > 0.5 ? d - 1.0 : d;
  return d < -0.5 ? d + 1.0 : d;
}

template <bool Viscous, DensityDiffusion Diffusion, bool Shifting>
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
  const std::int32_t* __restrict index = nb.index;
  const double R2 = w.R2, invH = w.invH, G = w.G, wide = t.viscousWide, narrow = t.viscousNarrow;
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double xi = x[i], yi = y[i], ui = u[i], vi = v[i], rhoi = rho[i];
    const double pi = t.ownPressure * P[i];
    const double gXi = Diffusion == DensityDiffusion::Antuono ? gX[i] : 0.0;
    const double gYi = Diffusion == DensityDiffusion::Antuono ? gY[i] : 0.0;
    double ax = 0, ay = 0, vx = 0, vy = 0, diff = 0, grx = 0, gry = 0;
    double gux = 0, guy = 0, gvx = 0, gvy = 0, bxx = 0, bxy = 0, byx = 0, byy = 0;
    long pairs = 0;
    const std::int32_t begin = nb.start[i], end = nb.start[i + 1];
#pragma omp simd reduction(+ : ax, ay, vx, vy, diff, grx, gry, gux, guy, gvx, gvy, bxx, bxy, \
                               byx, byy, pairs)
    for (std::int32_t k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(index[k]);
      const double dx = wrap(xi - x[j]), dy = wrap(yi - y[j]);
      const double r2 = dx * dx + dy * dy;
      const double q = std::sqrt(r2) * invH;
      const double tw = std::max(0.0, 1.0 - 0.5 * q);
      const double f = G * tw * tw * tw * V[j];
      const double gx = dx * f, gy = dy * f;  // grad_i W_ij V_j
      const double du = u[j] - ui, dv = v[j] - vi, drho = rho[j] - rhoi;
      gux += du * gx;
      guy += du * gy;
      gvx += dv * gx;
      gvy += dv * gy;
      bxx -= gx * dx;
      bxy -= gx * dy;
      byx -= gy * dx;
      byy -= gy * dy;
      if constexpr (Shifting) {
        grx += drho * gx;
        gry += drho * gy;
      }
      const double pij = pi + P[j];
      ax -= pij * gx;
      ay -= pij * gy;
      if constexpr (Viscous) {
        const double t1 = std::max(0.0, 1.0 - M_SQRT1_2 * q);
        const double kv = (wide * tw * tw * tw + narrow * t1 * t1 * t1) * V[j];
        vx += du * kv;
        vy += dv * kv;
      }
      if constexpr (Diffusion == DensityDiffusion::MolteniColagrossi) {
        diff -= 2.0 * drho * f;
      } else if constexpr (Diffusion == DensityDiffusion::Antuono) {
        diff -= 2.0 * drho * f + (gXi + gX[j]) * gx + (gYi + gY[j]) * gy;
      }
      pairs += r2 < R2 ? 1 : 0;
    }
    out.pairs[i] = static_cast<std::uint64_t>(pairs);
    VelocityGradient g;
    g.gux = gux;
    g.guy = guy;
    g.gvx = gvx;
    g.gvy = gvy;
    g.b = RenormalisationMatrix{bxx, bxy, byx, byy};
    const double div = t.renormalised ? g.divergence() : gux + gvy;
    double drhodt = -rhoi * div + t.diffusionCoefficient * diff;
    if (t.consistent) g.b.solve(ax, ay, ax, ay);
    double dudt = (ax + t.K * vx) / rhoi, dvdt = (ay + t.K * vy) / rhoi;
    double xdot = ui, ydot = vi;
    if constexpr (Shifting) {
      const double su = t.shiftU[i], sv = t.shiftV[i];
      double fx, fy;
      g.b.solve(gux, guy, fx, fy);
      dudt += su * fx + sv * fy;
      g.b.solve(gvx, gvy, fx, fy);
      dvdt += su * fx + sv * fy;
      g.b.solve(grx, gry, fx, fy);
      drhodt += su * fx + sv * fy;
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

template <bool Viscous, DensityDiffusion Diffusion>
void ratesShifting(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                   const RateTerms& t, const Rates& out) {
  if (t.shifting)
    ratesFor<Viscous, Diffusion, true>(n, s, nb, w, t, out);
  else
    ratesFor<Viscous, Diffusion, false>(n, s, nb, w, t, out);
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

void densityDerivatives(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                        double* gradX, double* gradY, double* lap) {
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict rho = s.rho;
  const double* __restrict V = s.V;
  const std::int32_t* __restrict index = nb.index;
  const double invH = w.invH, G = w.G;
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double xi = x[i], yi = y[i], rhoi = rho[i];
    double gx = 0, gy = 0, l = 0, bxx = 0, bxy = 0, byx = 0, byy = 0;
    const std::int32_t begin = nb.start[i], end = nb.start[i + 1];
#pragma omp simd reduction(+ : gx, gy, l, bxx, bxy, byx, byy)
    for (std::int32_t k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(index[k]);
      const double dx = wrap(xi - x[j]), dy = wrap(yi - y[j]);
      const double q = std::sqrt(dx * dx + dy * dy) * invH;
      const double tw = std::max(0.0, 1.0 - 0.5 * q);
      const double f = G * tw * tw * tw * V[j];
      const double wx = dx * f, wy = dy * f;
      const double d = rho[j] - rhoi;
      bxx -= wx * dx;
      bxy -= wx * dy;
      byx -= wy * dx;
      byy -= wy * dy;
      gx += d * wx;
      gy += d * wy;
      l -= 2.0 * d * f;
    }
    if (gradX) RenormalisationMatrix{bxx, bxy, byx, byy}.solve(gx, gy, gradX[i], gradY[i]);
    if (lap) lap[i] = l;
  }
}

template <bool Fourth>
void shiftingFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w, double C,
                 double R, double e, double w0, double bound, double* su, double* sv) {
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict V = s.V;
  const std::int32_t* __restrict index = nb.index;
  const double invH = w.invH, G = w.G, A = w.A / w0;
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double xi = x[i], yi = y[i];
    double sx = 0, sy = 0;
    const std::int32_t begin = nb.start[i], end = nb.start[i + 1];
#pragma omp simd reduction(+ : sx, sy)
    for (std::int32_t k = begin; k < end; ++k) {
      const auto j = static_cast<std::size_t>(index[k]);
      const double dx = wrap(xi - x[j]), dy = wrap(yi - y[j]);
      const double q = std::sqrt(dx * dx + dy * dy) * invH;
      const double tw = std::max(0.0, 1.0 - 0.5 * q), t2 = tw * tw;
      const double ratio = A * t2 * t2 * (2.0 * q + 1.0), r2 = ratio * ratio;
      const double f = (1.0 + R * (Fourth ? r2 * r2 : std::pow(ratio, e))) * G * t2 * tw * V[j];
      sx += dx * f;
      sy += dy * f;
    }
    double ux = -C * sx, uy = -C * sy;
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
  if (e == 4.0)
    shiftingFor<true>(n, s, nb, w, C, R, e, w0, bound, su, sv);
  else
    shiftingFor<false>(n, s, nb, w, C, R, e, w0, bound, su, sv);
}

}  // namespace

Table table() {
#define WCTGV_STR2(s) #s
#define WCTGV_STR(s) WCTGV_STR2(s)
  return Table{WCTGV_STR(WCTGV_KERNEL_ISA), &rates, &densityDerivatives, &shiftingVelocity};
}

#ifdef WCTGV_KERNEL_SUPPORTED
bool supported() { return WCTGV_KERNEL_SUPPORTED; }
#endif

}  // namespace wctgv::sph::kernels::WCTGV_KERNEL_ISA
