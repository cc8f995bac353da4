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
#include "sph/pair_physics.hpp"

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

// The lane type for pair_physics.hpp: W partners at once.
struct Lanes {
  using L = vd;
  static vd positive(vd a) { return a > vd{} ? a : vd{}; }  // max(0, a)
  static vd power(vd a, double e) {
    for (int k = 0; k < W; ++k) a[k] = std::pow(a[k], e);
    return a;
  }
};

// Particle j's values, W lanes from j on. It holds the pass's arrays by reference, as the
// neighbour loop's lambda does: the pass's own (restrict) pointers, not copies of them.
struct Partner {
  std::size_t j;
  const double* __restrict const& u_;
  const double* __restrict const& v_;
  const double* __restrict const& rho_;
  const double* __restrict const& V_;
  const double* __restrict const& P_;
  const double* __restrict const& gX_;
  const double* __restrict const& gY_;
  const double* __restrict const& tU_;
  const double* __restrict const& tV_;
  vd u() const { return load(u_ + j); }
  vd v() const { return load(v_ + j); }
  vd rho() const { return load(rho_ + j); }
  vd V() const { return load(V_ + j); }
  vd P() const { return load(P_ + j); }
  vd gX() const { return load(gX_ + j); }
  vd gY() const { return load(gY_ + j); }
  vd tu() const { return load(tU_ + j); }
  vd tv() const { return load(tV_ + j); }
};

// A half-pair pass's sink: particle i's share into its registers, j's into j's slots.
struct HalfPair {
  vd* own;
  const Sums& sums;
  std::size_t partner;
  void i(int k, vd a) const { own[k] += a; }
  void j(int k, vd a) const { sums.add(k, partner, a); }
};

template <class Var, bool Images>
void ratesFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
              const RateTerms& t, const Rates& out, const Scratch& sc) {
  using namespace physics;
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
  const double R2 = w.R2, invH = w.invH;
  const RateConstants c(w, t);
  const auto count = static_cast<long>(n);
  const Sums sums(sc);
  // firstprivate: shared, the outlined region reads these through pointers and, since a scratch
  // store might alias any of them, reloads each after every store (164 instructions a window
  // instead of 144).
#pragma omp parallel firstprivate(x, y, u, v, rho, V, P, gX, gY, tU, tV, R2, invH, c, sums)
  {
    inBlockPhases(nb, [&](std::size_t i, int block) {
      const vd xi = splat(x[i]), yi = splat(y[i]);
      const RateSelf<vd> me{splat(u[i]),
                            splat(v[i]),
                            splat(rho[i]),
                            splat(c.own * P[i]),
                            splat(V[i]),
                            splat(Var::antuono ? gX[i] : 0.0),
                            splat(Var::antuono ? gY[i] : 0.0),
                            splat(Var::tilde ? tU[i] : 0.0),
                            splat(Var::tilde ? tV[i] : 0.0)};
      vd own[rateSlots] = {};
      vl pairs{};
      forNeighbours<Visit::Half, Images>(
          i, n, nb, block, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
            const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
            const vd r2 = dx * dx + dy * dy;
            const vd q = valid ? vsqrt(r2) * invH : splat(4.0);  // beyond the radius: no weight
            const Partner pj{j, u, v, rho, V, P, gX, gY, tU, tV};
            const HalfPair sink{own, sums, j};
            ratePair<Lanes, Var>(c, me, pj, dx, dy, q, sink);
            pairs -= valid & (r2 < splat(R2));  // true is -1
          });
      long long within = 0;
      for (int l = 0; l < W; ++l) within += pairs[l];
      out.pairs[i] = static_cast<std::uint64_t>(2 * within);  // each pair from both sides
      auto keep = [&](int k) { sums.keep(k, i, own[k]); };
      // Constant slots, not a loop over them: the registers stay registers (own[] scalarised).
      keep(AX);
      keep(AY);
      keep(GUX);
      keep(GUY);
      keep(GVX);
      keep(GVY);
      if constexpr (Var::viscous > 0) {
        keep(VX);
        keep(VY);
      }
      if constexpr (Var::moments) {
        keep(VMX);
        keep(VMY);
        keep(VQXX);
        keep(VQXY);
        keep(VQYY);
      }
      if constexpr (Var::fit) {
        keep(LX);
        keep(LY);
        keep(LAU);
        keep(LBU);
        keep(LAV);
        keep(LBV);
      }
      if constexpr (Var::diffusion != DensityDiffusion::None) keep(DIFF);
      if constexpr (Var::ownGradient) {
        keep(GRX);
        keep(GRY);
      }
      if constexpr (Var::tilde) {
        keep(TUX);
        keep(TUY);
        keep(TVX);
        keep(TVY);
      }
      if constexpr (!Var::givenB) {
        keep(RBXX);
        keep(RBXY);
        keep(RBYY);
      }
    });
    auto finish = [&](auto renormalised) {
#pragma omp for schedule(static)
      for (long li = 0; li < count; ++li) {
        const auto i = static_cast<std::size_t>(li);
        const ParticleRate q = finishRatePair<Var, decltype(renormalised)::value>(
            t, i, u[i], v[i], rho[i], [&](int k) { return sums.take(k, i); });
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

void rates(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
           const RateTerms& t, const Rates& out, const Scratch& sc) {
  physics::withRateVariant(t, [&](auto variant) {
    using Var = decltype(variant);
    if (nb.images)
      ratesFor<Var, true>(n, s, nb, w, t, out, sc);
    else
      ratesFor<Var, false>(n, s, nb, w, t, out, sc);
  });
}

template <int Shift, bool Images, bool Velocity, bool Moments, bool Fit>
void densityFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                const DensityOutputs& o, const Scratch& sc) {
  using namespace physics;
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict u = s.u;
  const double* __restrict v = s.v;
  const double* __restrict rho = s.rho;
  const double* __restrict V = s.V;
  const double* __restrict none = nullptr;  // the partner's arrays this pass does not read
  const double invH = w.invH;
  const DensityConstants c{w.G,
                           Shift ? w.A / o.shift->w0 : 0.0,
                           Shift ? o.shift->R : 0.0,
                           Shift ? o.shift->e : 0.0,
                           Fit ? o.fit->wide : 0.0,
                           Fit ? o.fit->narrow : 0.0};
  const auto count = static_cast<long>(n);
  const Sums sums(sc);
#pragma omp parallel firstprivate(x, y, u, v, rho, V, none, invH, c, sums)  // as in ratesFor
  {
    inBlockPhases(nb, [&](std::size_t i, int block) {
      const vd xi = splat(x[i]), yi = splat(y[i]);
      const DensitySelf<vd> me{splat(rho[i]), splat(V[i]), splat(Velocity ? u[i] : 0.0),
                               splat(Velocity ? v[i] : 0.0)};
      vd own[densitySlots] = {};
      forNeighbours<Visit::Half, Images>(
          i, n, nb, block, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
            const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
            const vd q = valid ? vsqrt(dx * dx + dy * dy) * invH : splat(4.0);
            const Partner pj{j, u, v, rho, V, none, none, none, none, none};
            const HalfPair sink{own, sums, j};
            densityPair<Lanes, Shift, Velocity, Moments, Fit>(c, me, pj, dx, dy, q, sink);
          });
      auto keep = [&](int k) { sums.keep(k, i, own[k]); };
      keep(BXX);
      keep(BXY);
      keep(BYY);
      keep(GX);
      keep(GY);
      keep(LAP);
      if constexpr (Moments) {
        keep(MX);
        keep(MY);
      }
      if constexpr (Shift > 0) {
        keep(SX);
        keep(SY);
      }
      if constexpr (Velocity) {
        keep(LAPU);
        keep(LAPV);
      }
      if constexpr (Fit) {
        keep(K1X);
        keep(K1Y);
        keep(K2XX);
        keep(K2XY);
        keep(K2YY);
        keep(F3XXX);
        keep(F3XXY);
        keep(F3XYY);
        keep(F3YYY);
        keep(F4XXXX);
        keep(F4XXXY);
        keep(F4XXYY);
        keep(F4XYYY);
        keep(F4YYYY);
      }
    });
#pragma omp for schedule(static)
    for (long li = 0; li < count; ++li) {
      const auto i = static_cast<std::size_t>(li);
      finishDensityPair<Shift, Velocity, Moments, Fit>(o, i,
                                                       [&](int k) { return sums.take(k, i); });
    }
  }
}

void densityDerivatives(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                        const DensityOutputs& o, const Scratch& sc) {
  physics::withDensityVariant(o, [&](auto shiftKind, auto velocity, auto moments, auto fit) {
    constexpr int Shift = decltype(shiftKind)::value;
    constexpr bool Velocity = decltype(velocity)::value, Moments = decltype(moments)::value;
    constexpr bool Fit = decltype(fit)::value;
    if (nb.images)
      densityFor<Shift, true, Velocity, Moments, Fit>(n, s, nb, w, o, sc);
    else
      densityFor<Shift, false, Velocity, Moments, Fit>(n, s, nb, w, o, sc);
  });
}

// Particle i's own share of each pair, where each particle sums all its pairs itself.
struct OwnShare {
  vd* own;
  void i(int k, vd a) const { own[k] += a; }
  void j(int, vd) const {}
};

// Every pair from both sides (Visit::All, no scratch): the shifting velocity alone, where no
// density pass runs.
template <int Shift, bool Images>
void shiftingFor(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                 const Shifting& shift) {
  using namespace physics;
  const double* __restrict x = s.x;
  const double* __restrict y = s.y;
  const double* __restrict V = s.V;
  const double* __restrict none = nullptr;
  const double invH = w.invH;
  const DensityConstants c{w.G, w.A / shift.w0, shift.R, shift.e};
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const vd xi = splat(x[i]), yi = splat(y[i]);
    vd own[densitySlots] = {};
    const OwnShare sink{own};
    forNeighbours<Visit::All, Images>(
        i, n, nb, -1, xi, yi, [&](std::size_t j, vl valid, vd xs, vd ys) {
          const vd dx = delta<Images>(xs - load(x + j)), dy = delta<Images>(ys - load(y + j));
          const vd q = valid ? vsqrt(dx * dx + dy * dy) * invH : splat(4.0);
          const Partner pj{j, none, none, none, V, none, none, none, none, none};
          shiftingPair<Lanes, Shift>(c, pj, dx, dy, q, sink);
        });
    shiftingVelocityOf(sum(own[SX]), sum(own[SY]), shift, i);
  }
}

void shiftingVelocity(std::size_t n, const Fields& s, const Neighbours& nb, const Kernel& w,
                      const Shifting& shift) {
  if (shift.e == 4.0 && nb.images)
    shiftingFor<1, true>(n, s, nb, w, shift);
  else if (shift.e == 4.0)
    shiftingFor<1, false>(n, s, nb, w, shift);
  else if (nb.images)
    shiftingFor<2, true>(n, s, nb, w, shift);
  else
    shiftingFor<2, false>(n, s, nb, w, shift);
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
