// The pair kernels' one source (pair_kernels.hpp), included by one file per instruction set with
// WCTGV_KERNEL_ISA naming its namespace; the vector width W follows from the instruction set the
// file is compiled for. Each particle's sums run over its ranges in the list's order, lane by lane,
// and the lanes are added in a fixed order at the end, so a result does not depend on the thread
// count; it does on W (the order of the partial sums), by round-off.
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "sph/pair_kernels.hpp"
#include "sph/rate_finish.hpp"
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

// Which of particle i's neighbours a pass visits: all of them, or (half-pair passes) each pair
// from one side only. That side is the lower index, except across the periodic seam in y (a range
// whose image is shifted in y, whose indices are about n apart), where it is the higher one: so
// each particle evaluates about half its pairs wherever it lies, and the blocks of rows that the
// threads share get equal work (with the lower index alone, the first rows would do all theirs
// and the last rows none). Both sides of a pair see the same kind of range (the images are each
// other's negatives). Without images (nearest-image mode) the lower index always.
enum class Visit { All, Half };

// Calls f(k, valid, xs, ys) for the W-lane windows over particle i's neighbour ranges (those that
// `Which` visits): lanes k .. k + W - 1, of which `valid` are in the range and not yet seen, and
// (xs, ys) particle i's position less the range's periodic image offset. The window at a range's
// end is moved back to stay inside the arrays (n >= W; a scene has at least 16 particles), its
// lanes before the range's rest masked, so no array needs padding. A half-pair pass adds every
// lane of a window into the scratch, the masked ones too (+0): a read and a write of another
// particle's sum. So there its windows also stay inside the block that holds the range (`block`
// is particle i's, NeighbourList::blocks()): a window that ran past a range ending at the last
// row of the next block would rewrite the first sums of the block after it, which another thread
// adds into at the same time, and lose that thread's adds (issue 23's run-to-run differences on
// two threads).
template <Visit Which, bool Images, class F>
inline void forNeighbours(std::size_t i, std::size_t n, const Neighbours& nb, int block, vd xi,
                          vd yi, F&& f) {
  vl lane;
  for (int l = 0; l < W; ++l) lane[l] = l;
  const std::int32_t* range = nb.range + 3 * nb.stride * i;
  const auto self = static_cast<std::int32_t>(i);
  const std::int32_t* blocks = nb.blocks;
  for (std::int32_t r = 0; r < nb.count[i]; ++r) {
    std::int32_t a = range[3 * r], b = range[3 * r + 1];
    const std::int32_t image = range[3 * r + 2];
    auto end = static_cast<std::int32_t>(n);
    if constexpr (Which == Visit::Half) {
      if (Images && image / 3 != 1)
        b = std::min(b, self);
      else
        a = std::max(a, self + 1);
      if (a >= b) continue;
      // The range lies in particle i's block or the next (cyclically).
      if (nb.nblocks > 1) {
        const int next = block + 1 < nb.nblocks ? block + 1 : 0;
        end = a >= blocks[block] && a < blocks[block + 1] ? blocks[block + 1] : blocks[next + 1];
      }
    }
    const std::int32_t last = end - W;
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

// The half-pair passes: pair (i, j) is evaluated once, from i (Visit::Half). Particle i's share is
// summed in registers; j's, the same terms with V_i for V_j and the sign of the antisymmetric ones
// flipped, goes into j's slots of the scratch. The particles are taken block by block
// (NeighbourList::blocks()), the even blocks at once and then the odd ones: a block adds into
// itself and the next only, so no two threads add into one particle, and each particle's sum is
// taken in the same order whatever the thread count (the same bits from one thread or two).
// `Sums` names a pass's slots.
class Sums {
 public:
  explicit Sums(const Scratch& sc) : base_(sc.sums), stride_(sc.stride) {}
  // Particle j's slot k, W lanes from j on: += c.
  void add(int k, std::size_t j, vd c) const {
    double* p = slot(k) + j;
    const vd sum = load(p) + c;
    std::memcpy(p, &sum, sizeof sum);
  }
  // Particle i's own share of slot k, its lanes summed: += a.
  void keep(int k, std::size_t i, vd a) const { slot(k)[i] += sum(a); }
  // Particle i's total of slot k, leaving the slot zero for the next pass.
  double take(int k, std::size_t i) const {
    double& v = slot(k)[i];
    const double s = v;
    v = 0;
    return s;
  }

 private:
  double* slot(int k) const { return base_ + static_cast<std::size_t>(k) * stride_; }
  double* base_;
  std::size_t stride_;
};

// Calls f(i, block) for every particle: the even blocks, then (after the worksharing loop's
// barrier) the odd ones, each block in index order by one thread. Inside a parallel region.
template <class F>
inline void inBlockPhases(const Neighbours& nb, F&& f) {
  for (int phase = 0; phase < 2; ++phase) {
#pragma omp for schedule(static)
    for (int b = phase; b < nb.nblocks; b += 2)
      for (std::int32_t i = nb.blocks[b]; i < nb.blocks[b + 1]; ++i)
        f(static_cast<std::size_t>(i), b);
  }
}

// The rates pass's slots.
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
  VMX,
  VMY
};

// GivenB: B comes from the density-derivative pass. With Antuono's diffusion the ALE term's
// density gradient is that pass's renormalised one too: fewer sums here, fewer registers spilled.
// Tilde: the ALE term's velocity gradient is of u~ = u - a lap u (t.tildeU), its own sums.
// Viscous: 0 none, 1 the two Laplacians' kernels, 2 the sixth-order filter's third one too.
// Moments: the viscous sums' first moment too (moved particles: RateTerms::latticeTrace).
template <int Viscous, DensityDiffusion Diffusion, bool Shifting, bool GivenB, bool Images,
          bool Tilde, bool Moments = false>
void ratesFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
              const RateTerms& t, const Rates& out, const Scratch& sc) {
  constexpr bool antuono = Diffusion == DensityDiffusion::Antuono;
  constexpr bool ownGradient = Shifting && !antuono;  // the ALE term's density gradient
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict u = s.u;
  const double* __restrict v = s.v;
  const double* __restrict rho = s.rho;
  const double* __restrict V = s.V;
  const double* __restrict P = s.P;
  const double* __restrict gX = t.gradRhoX;
  const double* __restrict gY = t.gradRhoY;
  const double* __restrict tU = t.tildeU;
  const double* __restrict tV = t.tildeV;
  const double R2 = w.R2, invH = w.invH, G = w.G, wide = t.viscousWide, narrow = t.viscousNarrow;
  const double quarter = t.viscousQuarter;
  const double own = t.ownPressure;
  const auto count = static_cast<long>(n);
  const Sums sums(sc);
  // firstprivate: shared, the outlined region reads these through pointers and, since a scratch
  // store might alias any of them, reloads each after every store (164 instructions a window
  // instead of 144).
#pragma omp parallel firstprivate(x, y, u, v, rho, V, P, gX, gY, tU, tV, R2, invH, G, wide, \
                                  narrow, own, sums)
  {
    auto add = [&sums](int k, std::size_t j, vd c) { sums.add(k, j, c); };
    inBlockPhases(nb, [&](std::size_t i, int block) {
      const vd xi = splat(x[i]), yi = splat(y[i]), uI = splat(u[i]), vI = splat(v[i]);
      const vd rhoI = splat(rho[i]), pI = splat(own * P[i]), Vi = splat(V[i]);
      const vd gXi = splat(antuono ? gX[i] : 0.0), gYi = splat(antuono ? gY[i] : 0.0);
      vd ax{}, ay{}, vx{}, vy{}, diff{}, grx{}, gry{};
      vd gux{}, guy{}, gvx{}, gvy{}, bxx{}, bxy{}, byy{};
      vd tux{}, tuy{}, tvx{}, tvy{}, vmx{}, vmy{};
      const vd tUi = splat(Tilde ? tU[i] : 0.0), tVi = splat(Tilde ? tV[i] : 0.0);
      vl pairs{};
      forNeighbours<Visit::Half, Images>(
          i, n, nb, block, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
            const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
            const vd r2 = dx * dx + dy * dy;
            const vd q = valid ? vsqrt(r2) * invH : splat(4.0);  // beyond the radius: no weight
            const vd tw = positive(1.0 - 0.5 * q), t3 = tw * tw * tw;
            const vd F = G * t3;
            const vd gx = dx * F, gy = dy * F;  // grad_i W_ij
            const vd Vj = load(V + j);
            const vd gxj = gx * Vj, gyj = gy * Vj, gxi = gx * Vi, gyi = gy * Vi;
            const vd du = load(u + j) - uI, dv = load(v + j) - vI;
            gux += du * gxj;
            guy += du * gyj;
            gvx += dv * gxj;
            gvy += dv * gyj;
            add(GUX, j, du * gxi);  // (u_i - u_j) grad_j W_ji: the same sign
            add(GUY, j, du * gyi);
            add(GVX, j, dv * gxi);
            add(GVY, j, dv * gyi);
            if constexpr (Tilde) {
              const vd dtu = load(tU + j) - tUi, dtv = load(tV + j) - tVi;
              tux += dtu * gxj;
              tuy += dtu * gyj;
              tvx += dtv * gxj;
              tvy += dtv * gyj;
              add(TUX, j, dtu * gxi);
              add(TUY, j, dtu * gyi);
              add(TVX, j, dtv * gxi);
              add(TVY, j, dtv * gyi);
            }
            if constexpr (!GivenB) {
              // B is symmetric: sum gx dy = sum gy dx; and the same for j (r_ij grad_j W_ji).
              bxx -= gxj * dx;
              bxy -= gxj * dy;
              byy -= gyj * dy;
              add(RBXX, j, -(gxi * dx));
              add(RBXY, j, -(gxi * dy));
              add(RBYY, j, -(gyi * dy));
            }
            if constexpr (ownGradient || Diffusion != DensityDiffusion::None) {
              const vd drho = load(rho + j) - rhoI;
              if constexpr (ownGradient) {
                grx += drho * gxj;
                gry += drho * gyj;
                add(GRX, j, drho * gxi);
                add(GRY, j, drho * gyi);
              }
              if constexpr (Diffusion != DensityDiffusion::None) {
                vd d = 2.0 * drho * F;
                if constexpr (antuono) d += (gXi + load(gX + j)) * gx + (gYi + load(gY + j)) * gy;
                diff -= d * Vj;
                add(DIFF, j, d * Vi);  // antisymmetric
              }
            }
            // p_ij = own p_i + p_j; j's is own p_ij, with grad_j W_ji = -grad_i W_ij.
            const vd pij = pI + load(P + j), pji = own * pij;
            ax -= pij * gxj;
            ay -= pij * gyj;
            add(AX, j, pji * gxi);
            add(AY, j, pji * gyi);
            if constexpr (Viscous > 0) {
              const vd t1 = positive(1.0 - M_SQRT1_2 * q);
              vd kv = wide * t3 + narrow * t1 * t1 * t1;
              if constexpr (Viscous == 2) {
                const vd t2 = positive(1.0 - q);
                kv += quarter * t2 * t2 * t2;
              }
              const vd kvj = kv * Vj, kvi = kv * Vi;
              vx += du * kvj;
              vy += dv * kvj;
              add(VX, j, -(du * kvi));  // antisymmetric
              add(VY, j, -(dv * kvi));
              if constexpr (Moments) {
                vmx += dx * kvj;
                vmy += dy * kvj;
                add(VMX, j, -(dx * kvi));  // antisymmetric
                add(VMY, j, -(dy * kvi));
              }
            }
            pairs -= valid & (r2 < splat(R2));  // true is -1
          });
      long long within = 0;
      for (int l = 0; l < W; ++l) within += pairs[l];
      out.pairs[i] = static_cast<std::uint64_t>(2 * within);  // each pair from both sides
      auto keep = [&sums, i](int k, vd a) { sums.keep(k, i, a); };
      keep(AX, ax);
      keep(AY, ay);
      keep(GUX, gux);
      keep(GUY, guy);
      keep(GVX, gvx);
      keep(GVY, gvy);
      if constexpr (Viscous > 0) {
        keep(VX, vx);
        keep(VY, vy);
      }
      if constexpr (Viscous > 0 && Moments) {
        keep(VMX, vmx);
        keep(VMY, vmy);
      }
      if constexpr (Diffusion != DensityDiffusion::None) keep(DIFF, diff);
      if constexpr (ownGradient) {
        keep(GRX, grx);
        keep(GRY, gry);
      }
      if constexpr (Tilde) {
        keep(TUX, tux);
        keep(TUY, tuy);
        keep(TVX, tvx);
        keep(TVY, tvy);
      }
      if constexpr (!GivenB) {
        keep(RBXX, bxx);
        keep(RBXY, bxy);
        keep(RBYY, byy);
      }
    });
    auto finish = [&](auto renormalised) {
#pragma omp for schedule(static)
      for (long li = 0; li < count; ++li) {
        const auto i = static_cast<std::size_t>(li);
        RateSums r;
        r.g.gux = sums.take(GUX, i);
        r.g.guy = sums.take(GUY, i);
        r.g.gvx = sums.take(GVX, i);
        r.g.gvy = sums.take(GVY, i);
        if constexpr (GivenB) {
          r.g.b = RenormalisationMatrix{t.b[3 * i], t.b[3 * i + 1], t.b[3 * i + 1], t.b[3 * i + 2]};
        } else {
          const double bXX = sums.take(RBXX, i), bXY = sums.take(RBXY, i);
          r.g.b = RenormalisationMatrix{bXX, bXY, bXY, sums.take(RBYY, i)};
        }
        r.ax = sums.take(AX, i);
        r.ay = sums.take(AY, i);
        if constexpr (Viscous > 0) {
          r.vx = sums.take(VX, i);
          r.vy = sums.take(VY, i);
        }
        if constexpr (Viscous > 0 && Moments) {
          r.mx = sums.take(VMX, i);
          r.my = sums.take(VMY, i);
        }
        if constexpr (Diffusion != DensityDiffusion::None) r.diff = sums.take(DIFF, i);
        if constexpr (ownGradient) {
          r.grx = sums.take(GRX, i);
          r.gry = sums.take(GRY, i);
        }
        if constexpr (Tilde) {
          r.aux = sums.take(TUX, i);
          r.auy = sums.take(TUY, i);
          r.avx = sums.take(TVX, i);
          r.avy = sums.take(TVY, i);
        } else {
          r.aux = r.g.gux;
          r.auy = r.g.guy;
          r.avx = r.g.gvx;
          r.avy = r.g.gvy;
        }
        const ParticleRate q = finishRates<decltype(renormalised)::value, Moments && (Viscous > 0)>(
            r, t, i, u[i], v[i], rho[i], antuono ? gX : nullptr, antuono ? gY : nullptr);
        out.rho[i] = q.rho;
        out.u[i] = q.u;
        out.v[i] = q.v;
        out.x[i] = q.x;
        out.y[i] = q.y;
      }
    };
    if (t.renormalised)
      finish(std::true_type{});
    else
      finish(std::false_type{});
  }
}

template <int Viscous, DensityDiffusion Diffusion, bool Images>
void ratesImages(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                 const RateTerms& t, const Rates& out, const Scratch& sc) {
  // Moved particles' viscous moments: only with a viscous term, never with tildeU (Eulerian).
  if constexpr (Viscous > 0) {
    if (t.latticeTrace > 0) {
      if (t.shifting && t.b)
        ratesFor<Viscous, Diffusion, true, true, Images, false, true>(n, s, nb, w, t, out, sc);
      else if (t.shifting)
        ratesFor<Viscous, Diffusion, true, false, Images, false, true>(n, s, nb, w, t, out, sc);
      else if (t.b)
        ratesFor<Viscous, Diffusion, false, true, Images, false, true>(n, s, nb, w, t, out, sc);
      else
        ratesFor<Viscous, Diffusion, false, false, Images, false, true>(n, s, nb, w, t, out, sc);
      return;
    }
  }
  if (t.shifting && t.tildeU && t.b)
    ratesFor<Viscous, Diffusion, true, true, Images, true>(n, s, nb, w, t, out, sc);
  else if (t.shifting && t.tildeU)
    ratesFor<Viscous, Diffusion, true, false, Images, true>(n, s, nb, w, t, out, sc);
  else if (t.shifting && t.b)
    ratesFor<Viscous, Diffusion, true, true, Images, false>(n, s, nb, w, t, out, sc);
  else if (t.shifting)
    ratesFor<Viscous, Diffusion, true, false, Images, false>(n, s, nb, w, t, out, sc);
  else if (t.b)
    ratesFor<Viscous, Diffusion, false, true, Images, false>(n, s, nb, w, t, out, sc);
  else
    ratesFor<Viscous, Diffusion, false, false, Images, false>(n, s, nb, w, t, out, sc);
}

template <int Viscous, DensityDiffusion Diffusion>
void ratesShifting(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                   const RateTerms& t, const Rates& out, const Scratch& sc) {
  if (nb.images)
    ratesImages<Viscous, Diffusion, true>(n, s, nb, w, t, out, sc);
  else
    ratesImages<Viscous, Diffusion, false>(n, s, nb, w, t, out, sc);
}

template <int Viscous>
void ratesDiffusion(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                    const RateTerms& t, const Rates& out, const Scratch& sc) {
  switch (t.diffusion) {
    case DensityDiffusion::None:
      return ratesShifting<Viscous, DensityDiffusion::None>(n, s, nb, w, t, out, sc);
    case DensityDiffusion::MolteniColagrossi:
      return ratesShifting<Viscous, DensityDiffusion::MolteniColagrossi>(n, s, nb, w, t, out, sc);
    case DensityDiffusion::Antuono:
      return ratesShifting<Viscous, DensityDiffusion::Antuono>(n, s, nb, w, t, out, sc);
  }
}

void rates(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
           const RateTerms& t, const Rates& out, const Scratch& sc) {
  if (t.viscous && t.viscousQuarter != 0)
    ratesDiffusion<2>(n, s, nb, w, t, out, sc);
  else if (t.viscous)
    ratesDiffusion<1>(n, s, nb, w, t, out, sc);
  else
    ratesDiffusion<0>(n, s, nb, w, t, out, sc);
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

enum DensitySlot { BXX, BXY, BYY, GX, GY, LAP, SX, SY, LAPU, LAPV, MX, MY };

// Shift: 0 none, 1 with e = 4 multiplied out, 2 with pow() (pow() per pair cost 16% of a run).
// Velocity: lap u and lap v too. Moments: lap rho on moved particles (latticeTrace).
template <int Shift, bool Images, bool Velocity, bool Moments>
void densityFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                double* gradX, double* gradY, double* lap, double* b, const Shifting* shift,
                double* lapU, double* lapV, double latticeTrace, const Scratch& sc) {
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict u = s.u;
  const double* __restrict v = s.v;
  const double* __restrict rho = s.rho;
  const double* __restrict V = s.V;
  const double invH = w.invH, G = w.G;
  const double A = Shift ? w.A / shift->w0 : 0.0, R = Shift ? shift->R : 0.0;
  const double e = Shift ? shift->e : 0.0;
  const auto count = static_cast<long>(n);
  const Sums sums(sc);
#pragma omp parallel firstprivate(x, y, u, v, rho, V, invH, G, A, R, e, sums)  // as in ratesFor
  {
    auto add = [&sums](int k, std::size_t j, vd c) { sums.add(k, j, c); };
    inBlockPhases(nb, [&](std::size_t i, int block) {
      const vd xi = splat(x[i]), yi = splat(y[i]), rhoi = splat(rho[i]), Vi = splat(V[i]);
      vd gx{}, gy{}, l{}, bxx{}, bxy{}, byy{}, sx{}, sy{}, lu{}, lv{}, mx{}, my{};
      const vd ui = splat(Velocity ? u[i] : 0.0), vi = splat(Velocity ? v[i] : 0.0);
      forNeighbours<Visit::Half, Images>(
          i, n, nb, block, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
            const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
            const vd q = valid ? vsqrt(dx * dx + dy * dy) * invH : splat(4.0);
            const vd tw = positive(1.0 - 0.5 * q);
            const vd F = G * tw * tw * tw;
            const vd Vj = load(V + j);
            const vd fj = F * Vj, fi = F * Vi;
            const vd wxj = dx * fj, wyj = dy * fj, wxi = dx * fi, wyi = dy * fi;
            const vd d = load(rho + j) - rhoi;
            // B and the gradient have j's terms of the same sign, the Laplacian the opposite.
            bxx -= wxj * dx;
            bxy -= wxj * dy;
            byy -= wyj * dy;
            add(BXX, j, -(wxi * dx));
            add(BXY, j, -(wxi * dy));
            add(BYY, j, -(wyi * dy));
            gx += d * wxj;
            gy += d * wyj;
            add(GX, j, d * wxi);
            add(GY, j, d * wyi);
            const vd d2 = 2.0 * d;
            l -= d2 * fj;
            add(LAP, j, d2 * fi);
            if constexpr (Moments) {
              mx += wxj;
              my += wyj;
              add(MX, j, -wxi);  // antisymmetric
              add(MY, j, -wyi);
            }
            if constexpr (Velocity) {
              const vd du2 = 2.0 * (load(u + j) - ui), dv2 = 2.0 * (load(v + j) - vi);
              lu -= du2 * fj;
              add(LAPU, j, du2 * fi);
              lv -= dv2 * fj;
              add(LAPV, j, dv2 * fi);
            }
            if constexpr (Shift > 0) {
              const vd t2 = tw * tw, ratio = A * t2 * t2 * (2.0 * q + 1.0), r2 = ratio * ratio;
              vd tensile = r2 * r2;
              if constexpr (Shift == 2)
                for (int k = 0; k < W; ++k) tensile[k] = std::pow(ratio[k], e);
              const vd c = 1.0 + R * tensile;
              sx += c * wxj;
              sy += c * wyj;
              add(SX, j, -(c * wxi));  // antisymmetric
              add(SY, j, -(c * wyi));
            }
          });
      auto keep = [&sums, i](int k, vd a) { sums.keep(k, i, a); };
      keep(BXX, bxx);
      keep(BXY, bxy);
      keep(BYY, byy);
      keep(GX, gx);
      keep(GY, gy);
      keep(LAP, l);
      if constexpr (Moments) {
        keep(MX, mx);
        keep(MY, my);
      }
      if constexpr (Shift > 0) {
        keep(SX, sx);
        keep(SY, sy);
      }
      if constexpr (Velocity) {
        keep(LAPU, lu);
        keep(LAPV, lv);
      }
    });
#pragma omp for schedule(static)
    for (long li = 0; li < count; ++li) {
      const auto i = static_cast<std::size_t>(li);
      if constexpr (Shift > 0) {
        const double sX = sums.take(SX, i);
        shiftingVelocityOf(sX, sums.take(SY, i), *shift, i);
      }
      const double bXX = sums.take(BXX, i), bXY = sums.take(BXY, i), bYY = sums.take(BYY, i);
      const double gX = sums.take(GX, i), gY = sums.take(GY, i);
      double lp = sums.take(LAP, i);
      const RenormalisationMatrix B{bXX, bXY, bXY, bYY};
      if (gradX) B.solve(gX, gY, gradX[i], gradY[i]);
      if constexpr (Moments) {
        const double mX = sums.take(MX, i), mY = sums.take(MY, i);
        lp = particleLaplacian(lp, B, gX, gY, mX, mY, latticeTrace);
      }
      if (lap) lap[i] = lp;
      if constexpr (Velocity) {
        lapU[i] = sums.take(LAPU, i);
        lapV[i] = sums.take(LAPV, i);
      }
      if (b) {
        b[3 * i] = bXX;
        b[3 * i + 1] = bXY;
        b[3 * i + 2] = bYY;
      }
    }
  }
}

template <bool Images, bool Velocity, bool Moments>
void densityKind(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                 double* gradX, double* gradY, double* lap, double* b, const Shifting* shift,
                 double* lapU, double* lapV, double trace, const Scratch& sc) {
  const int kind = !shift ? 0 : shift->e == 4.0 ? 1 : 2;
  if (kind == 0)
    densityFor<0, Images, Velocity, Moments>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV,
                                             trace, sc);
  if (kind == 1)
    densityFor<1, Images, Velocity, Moments>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV,
                                             trace, sc);
  if (kind == 2)
    densityFor<2, Images, Velocity, Moments>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV,
                                             trace, sc);
}

template <bool Images>
void densityImages(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                   double* gradX, double* gradY, double* lap, double* b, const Shifting* shift,
                   double* lapU, double* lapV, double trace, const Scratch& sc) {
  // Moved particles' lap rho: never with lap u (deconvolveAdvection is Eulerian only).
  if (trace > 0 && lap)
    densityKind<Images, false, true>(n, s, nb, w, gradX, gradY, lap, b, shift, nullptr, nullptr,
                                     trace, sc);
  else if (lapU)
    densityKind<Images, true, false>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV, trace,
                                     sc);
  else
    densityKind<Images, false, false>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV, trace,
                                      sc);
}

void densityDerivatives(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                        double* gradX, double* gradY, double* lap, double* b, const Shifting* shift,
                        double* lapU, double* lapV, double trace, const Scratch& sc) {
  if (nb.images)
    densityImages<true>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV, trace, sc);
  else
    densityImages<false>(n, s, nb, w, gradX, gradY, lap, b, shift, lapU, lapV, trace, sc);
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
    forNeighbours<Visit::All, Images>(
        i, n, nb, -1, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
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
