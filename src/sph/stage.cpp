// Each RK stage: the passes in their order, and what both engines do around them (the stage's
// volumes and pressures and the Eulerian du = -u, the deconvolution, the terms the passes take,
// the volume hold).
#include <algorithm>
#include <cmath>

#include "sph/pair_kernels.hpp"
#include "sph/rate_finish.hpp"
#include "sph/renormalisation.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {

void Solver::rates(const Particles& s, Rate& r) {
  const bool vector = engine_ == Engine::Vector;
  if (vector)
    vectorList(s);
  else
    cells_.build(s.x, s.y);
  stageFields(s);
  const kernels::Shifting shift = shiftingTerms();
  const bool shiftNow = shiftsNow(s);
  bool shifted = false;
  // The density pass: <grad rho> for Antuono's diffusion, lap rho for p~ (and lap u for u~), the
  // fit's moments of moved particles (laplacian_fit.hpp), and the shifting velocity with
  // them, sharing the kernel's evaluation.
  const bool fit = !fitMoments_.empty();
  if (diffusion() == DensityDiffusion::Antuono || deconvolution_ > 0 || fit) {
    const bool gradient = !gradRhoX_.empty();
    const kernels::LaplacianFit laplacianFit{fitWide_, fitNarrow_, fitMoments_.data()};
    // The vector engine's rates pass takes B from here (RateTerms::b); the reference one sums
    // its own.
    if (vector) renormalisation_.resize(3 * s.size());
    const kernels::DensityOutputs o{gradient ? gradRhoX_.data() : nullptr,
                                    gradient ? gradRhoY_.data() : nullptr,
                                    deconvolution_ > 0 ? lapRho_.data() : nullptr,
                                    renormalisation_.empty() ? nullptr : renormalisation_.data(),
                                    shiftNow ? &shift : nullptr,
                                    lapU_.empty() ? nullptr : lapU_.data(),
                                    lapV_.empty() ? nullptr : lapV_.data(),
                                    latticeTrace_,
                                    fit ? &laplacianFit : nullptr};
    vector ? vectorDensity(s, o) : referenceDensity(s, o);
    shifted = shiftNow;
  }
  deconvolve(s);
  if (shiftNow && !shifted) vector ? vectorShifting(s, shift) : referenceShifting(s, shift);
  vector ? vectorRates(s, rateTerms(), r) : referenceRates(s, rateTerms(), r);
  for (std::uint64_t c : pairsPerParticle_) pairs_ += c;
  if (scene_.sph.holdVolume) holdVolume(s, r);
}

kernels::Shifting Solver::shiftingTerms() {
  return kernels::Shifting{scene_.sph.shiftStrength * kernel_.h(),
                           scene_.sph.shiftR,
                           scene_.sph.shiftN,
                           kernel_.value(1.0 / scene_.cells),
                           shiftBound,
                           shiftU_.data(),
                           shiftV_.data()};
}

kernels::RateTerms Solver::rateTerms() const {
  const bool consistent = scene_.sph.pressureGradient == PressureGradient::Consistent;
  return kernels::RateTerms{viscous_,
                            scene_.sph.shifting || eulerian(),
                            scene_.sph.continuity == Continuity::Renormalised,
                            consistent,
                            diffusion(),
                            viscousFactor_,
                            viscousWide_,
                            viscousNarrow_,
                            viscousQuarter_,
                            scene_.sph.delta * kernel_.h() * c0_,
                            consistent ? -1.0 : 1.0,
                            gradRhoX_.data(),
                            gradRhoY_.data(),
                            renormalisation_.empty() ? nullptr : renormalisation_.data(),
                            shiftU_.data(),
                            shiftV_.data(),
                            tildeU_.empty() ? nullptr : tildeU_.data(),
                            tildeV_.empty() ? nullptr : tildeV_.data(),
                            fitMoments_.empty() ? 0.0 : latticeTrace_,
                            fitMoments_.empty() ? nullptr : fitMoments_.data(),
                            fitWide_,
                            fitNarrow_,
                            kernel_.h(),
                            nu_};
}

DensityDiffusion Solver::diffusion() const {
  return scene_.sph.delta > 0 ? scene_.sph.diffusion : DensityDiffusion::None;
}

bool Solver::eulerian() const {
  return scene_.sph.motion == ParticleMotion::Eulerian;
}

bool Solver::shiftsNow(const Particles& s) const {
  // The shifting velocity is taken at the start of each step and held over its stages; the
  // Eulerian one, -u, at every stage (stageFields), so that the particles do not move at all.
  return scene_.sph.shifting && !eulerian() && &s == &p_;
}

void Solver::stageFields(const Particles& s) {
  const double c2 = c0_ * c0_;
  const auto n = static_cast<long>(s.size());
  const bool fixed = eulerian();
#pragma omp parallel for schedule(static)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    // Fixed particles tile the lattice exactly: each one's area is 1/N^2, while m/rho is off by
    // the density's own O(Ma^2) and weighted every sum (the viscous Laplacian's most) by it, a
    // resolution-independent error (Re 100 against the spectral reference: U_L2rel 3.41e-4 at
    // 128^2 with m/rho, 1.59e-5 with the lattice's area; docs/sph.md).
    volume_[i] = fixed ? 1.0 / static_cast<double>(n) : s.m[i] / s.rho[i];
    pressure_[i] = c2 * (s.rho[i] - 1.0);
    if (fixed) {
      shiftU_[i] = -s.u[i];
      shiftV_[i] = -s.v[i];
    }
  }
}

void Solver::deconvolve(const Particles& s) {
  if (deconvolution_ <= 0) return;
  // u~ = u - a lap u with p~'s a (deconvolveAdvection): on the lattice the renormalised gradient
  // acts on a mode of wavenumber k as (1 - k^2 M4 / (6 b)) grad, Brookshaw's Laplacian as -b k^2.
  const double a = deconvolution_ / (c0_ * c0_);
  const bool velocity = !tildeU_.empty();
  const auto n = static_cast<long>(pressure_.size());
#pragma omp parallel for schedule(static)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    pressure_[i] -= deconvolution_ * lapRho_[i];
    if (velocity) {
      tildeU_[i] = s.u[i] - a * lapU_[i];
      tildeV_[i] = s.v[i] - a * lapV_[i];
    }
  }
}

void Solver::holdVolume(const Particles& s, Rate& r) const {
  // On the torus the velocity divergence integrates to zero, so the particles' volume
  // sum m/rho stays 1; the discrete rates (the renormalised divergence is not conservative, the
  // ALE and diffusion terms are not exactly) let it drift, and the mean pressure with it by
  // (1 - volume) / eps. The volume-weighted mean of d(ln rho)/dt is removed: d(sum m/rho)/dt = 0.
  // A serial sum: the same bits whatever the thread count.
  double rate = 0, volume = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    rate += volume_[i] * r.rho[i] / s.rho[i];
    volume += volume_[i];
  }
  const double c = rate / volume;
  const auto n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    r.rho[i] -= c * s.rho[i];
  }
}

}  // namespace wctgv::sph
