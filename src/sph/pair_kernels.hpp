// The SPH passes over the neighbour list, in explicit vectors of W lanes (GCC's vector
// extensions) over each contiguous range of neighbours: unit-stride loads, no gathers, no
// branches (pairs beyond the radius, and lanes outside the range, contribute zeros). The same
// source is compiled for AVX-512, AVX2 and baseline x86-64 (pair_kernels_*.cpp) and the best one
// the running CPU supports is chosen once, at run time, so one binary is fast on this machine and
// still runs on one without AVX-512.
#pragma once

#include <cstddef>
#include <cstdint>

#include "scene/sph_params.hpp"

namespace wctgv::sph::kernels {

struct Fields {
  const double *x, *y, *u, *v, *rho, *V, *P;  // V = m/rho, P = the pressure the momentum sums
};

// Particle i's neighbours: the index ranges [range[3 r], range[3 r + 1]) for r in
// [i stride, i stride + count[i]) (NeighbourList), the particle itself among them, each with its
// periodic image range[3 r + 2] = 3 (oy + 1) + ox + 1: x_i - x_j is x_i - (x_j + (ox, oy)) when
// `images` (positions are not wrapped between builds), else the nearest image.
struct Neighbours {
  const std::int32_t *count, *range;
  std::size_t stride;
  bool images;
  const std::int32_t* blocks;  // NeighbourList::blocks(): nblocks + 1 particle indices
  int nblocks;
};

// Wendland C2 with smoothing length h: (1/r) dW/dr = G t^3, W = A t^4 (2 q + 1), t = 1 - q/2.
struct Kernel {
  double R2, invH, G, A;
};

struct RateTerms {
  bool viscous, shifting, renormalised, consistent;
  DensityDiffusion diffusion;
  // nu lap u (and the filter) = K sum u_ji (wide t^3 + narrow t1^3 + quarter t2^3) V_j, t2 =
  // 1 - q (quarter is 0 but with the sixth-order filter)
  double K, viscousWide, viscousNarrow, viscousQuarter;
  double diffusionCoefficient;        // delta h c0
  double ownPressure;                 // p_i + p_j (1) or p_j - p_i (-1)
  const double *gradRhoX, *gradRhoY;  // Antuono's (or null)
  // B per particle (xx, xy, yy) from densityDerivatives over the same state, or null: then the
  // rates pass sums it itself. The same sums in the same order, so the same bits either way.
  const double* b;
  const double *shiftU, *shiftV;  // the shifting velocity (or null)
  // u~ = u - a lap u, v~ (deconvolveAdvection), or null: the ALE term's velocity gradient is
  // then <grad u~> (its own sums in this pass), else <grad u>.
  const double *tildeU, *tildeV;
  // Moved particles (motion lagrangian): the viscous sums are taken on the particle's own
  // neighbourhood, not the lattice's, by subtracting their first moment times <grad u>_i (exact
  // for linear u) and scaling by the lattice's tr B over the particle's (the second moment):
  // latticeTrace is tr B on the lattice, 0: the lattice's constants as they are (Eulerian).
  // There the viscous* kernels are the filter's alone, and nu lap u is the fit's
  // (laplacian_fit.hpp): fitMoments its moments per particle (14) from the density pass (null:
  // no viscous term and no filter), its kernel fitWide t^3 + fitNarrow t1^3, fitH = h.
  double latticeTrace = 0;
  const double* fitMoments = nullptr;
  double fitWide = 0, fitNarrow = 0, fitH = 0, nu = 0;
};

struct Rates {
  double *rho, *u, *v, *x, *y;
  std::uint64_t* pairs;  // per particle, pairs within the radius
};

// The shifting velocity du_i = -C sum_j [1 + R (W_ij / w0)^e] grad_i W_ij V_j, at most `bound`
// long, into (su, sv).
struct Shifting {
  double C, R, e, w0, bound;
  double *su, *sv;
};

// The half-pair passes' sums of each particle's share from its partners: scratchSlots arrays of
// n doubles, `stride` apart, all zero between passes (each pass leaves them so).
constexpr int scratchSlots = 29;
struct Scratch {
  double* sums;
  std::size_t stride;
};
// A window's adds go to the same particles' slots one after another: with slots n doubles apart
// and n a power of two (the studies' 64^2, 128^2, ...) their addresses agree in the low 12 bits,
// so each load waits for the store before it (4K aliasing: half the pair rate at 128^2 and 256^2).
// Slots a whole number of pages plus 320 bytes apart lie at 14 different offsets in a page.
inline std::size_t scratchStride(std::size_t n) {
  return (n + 511) / 512 * 512 + 40;
}

// Moved particles' fit (laplacian_fit.hpp): its kernel wide t^3 + narrow t1^3, and its moments
// per particle (fit::momentCount, out).
struct LaplacianFit {
  double wide, narrow;
  double* moments;
};

// The density pass's outputs; a null one is skipped. shift non-null: the shifting velocity in the
// same pass. lapU non-null: Brookshaw's lap u, lap v too. latticeTrace > 0 (moved particles): lap
// rho on the particle's own neighbourhood, its first moment times <grad rho>_i subtracted and
// scaled by latticeTrace / tr B_i (RateTerms).
struct DensityOutputs {
  double *gradX, *gradY;  // <grad rho>^L (renormalised)
  double* lap;            // Brookshaw's lap rho
  double* b;              // B (xx, xy, yy per particle), for the rates pass
  const Shifting* shift;
  double *lapU, *lapV;
  double latticeTrace;
  const LaplacianFit* fit = nullptr;  // the fit's moments too
};

struct Table {
  const char* isa;
  void (*rates)(std::size_t n, const Fields&, const Neighbours&, const Kernel&, const RateTerms&,
                const Rates&, const Scratch&);
  // Both passes evaluate each pair once (pair_kernels.inl), sharing the kernel's evaluation
  // between their outputs.
  void (*densityDerivatives)(std::size_t n, const Fields&, const Neighbours&, const Kernel&,
                             const DensityOutputs&, const Scratch&);
  // The shifting velocity alone (Shifting), where no density pass runs.
  void (*shiftingVelocity)(std::size_t n, const Fields&, const Neighbours&, const Kernel&,
                           const Shifting&);
};

// The fastest table the running CPU supports.
const Table& best();

namespace avx512 {
Table table();
bool supported();
}  // namespace avx512
namespace avx2 {
Table table();
bool supported();
}  // namespace avx2
namespace generic {
Table table();
}

}  // namespace wctgv::sph::kernels
