// The reference engine (Engine::Reference): the cell list walked pair by pair, scalar, one loop
// per combination of terms. The vector engine (vector_engine.cpp) is tested against it, and the
// benchmark's baseline is it.
#include <algorithm>
#include <cmath>

#include "sph/pair_kernels.hpp"
#include "sph/rate_finish.hpp"
#include "sph/renormalisation.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {

void Solver::referenceRates(const Particles& s, Rate& r) {
  cells_.build(s.x, s.y);
  stageFields(s);
  const DensityDiffusion d = diffusion();
  if (d == DensityDiffusion::Antuono || deconvolution_ > 0) densityGradients(s);
  deconvolve(s);
  if (shiftsNow(s)) shiftingVelocity(s);
  // Each combination is its own loop: an inviscid or diffusion-free scene pays nothing for them.
  const kernels::RateTerms t = rateTerms();
  if (t.shifting)
    dispatch<true>(t, s, r);
  else
    dispatch<false>(t, s, r);
}

void Solver::densityGradients(const Particles& s) {
  const double R2 = kernel_.radius() * kernel_.radius();
  const bool gradient = !gradRhoX_.empty(), laplacian = !lapRho_.empty();
  const bool velocity = !lapU_.empty(), moved = latticeTrace_ > 0;
  cells_.forEachParticle([&](std::size_t i) {
    RenormalisationMatrix b;
    double gx = 0, gy = 0, lap = 0, lu = 0, lv = 0, mx = 0, my = 0;
    cells_.forNeighbours(i, s.x, s.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      const double f = kernel_.gradientOverR(std::sqrt(r2)) * volume_[j];
      const double wx = dx * f, wy = dy * f;  // grad_i W_ij V_j
      const double d = s.rho[j] - s.rho[i];
      b.add(wx, wy, dx, dy);
      gx += d * wx;
      gy += d * wy;
      lap -= 2.0 * d * f;  // Brookshaw: 2 sum (rho_i - rho_j) r_ij . grad W / r^2 V_j
      if (moved) {  // the first moment, for moved particles' own lap rho
        mx += wx;
        my += wy;
      }
      if (velocity) {
        lu -= 2.0 * (s.u[j] - s.u[i]) * f;
        lv -= 2.0 * (s.v[j] - s.v[i]) * f;
      }
    });
    // <grad rho>^L = B^-1 sum (rho_j - rho_i) grad W V_j: exact for linear fields.
    if (gradient) b.solve(gx, gy, gradRhoX_[i], gradRhoY_[i]);
    if (laplacian)
      lapRho_[i] =
          latticeTrace_ > 0 ? particleLaplacian(lap, b, gx, gy, mx, my, latticeTrace_) : lap;
    if (velocity) {
      lapU_[i] = lu;
      lapV_[i] = lv;
    }
  });
}

void Solver::shiftingVelocity(const Particles& s) {
  // du_i = -S h U0 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j (Sun et al. 2019, S = 2 there
  // with U0 = Ma c0), at most U0 / 2. n = 4 is multiplied out: pow() per pair cost 16% of a run.
  const double R2 = kernel_.radius() * kernel_.radius(), h = kernel_.h();
  const double w0 = kernel_.value(1.0 / scene_.cells);
  const double C = scene_.sph.shiftStrength * h, bound = shiftBound;
  const double R = scene_.sph.shiftR, n = scene_.sph.shiftN;
  const bool fourth = n == 4.0;
  const double* V = volume_.data();
  cells_.forEachParticle([&](std::size_t i) {
    double sx = 0, sy = 0;
    cells_.forNeighbours(i, s.x, s.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double w = kernel_.value(r) / w0, w2 = w * w;
      const double f =
          (1.0 + R * (fourth ? w2 * w2 : std::pow(w, n))) * kernel_.gradientOverR(r) * V[j];
      sx += dx * f;
      sy += dy * f;
    });
    double ux = -C * sx, uy = -C * sy;
    const double len = std::sqrt(ux * ux + uy * uy);
    if (len > bound) {
      ux *= bound / len;
      uy *= bound / len;
    }
    shiftU_[i] = ux;
    shiftV_[i] = uy;
  });
}

namespace {
template <bool Renormalised>
ParticleRate finish(const RateSums& s, const kernels::RateTerms& t, std::size_t i, double ui,
                    double vi, double rhoi) {
  return t.latticeTrace > 0
             ? finishRates<Renormalised, true>(s, t, i, ui, vi, rhoi, nullptr, nullptr)
             : finishRates<Renormalised, false>(s, t, i, ui, vi, rhoi, nullptr, nullptr);
}
}  // namespace

template <bool Viscous, DensityDiffusion Diffusion, bool Shifting>
void Solver::pairLoop(const Particles& s, const kernels::RateTerms& t, Rate& r) {
  const double R2 = kernel_.radius() * kernel_.radius();
  const double invH = 1.0 / kernel_.h();
  std::vector<std::uint64_t>& pairs = pairsPerParticle_;
  // Per-particle volume and pressure once per evaluation, not once per pair: the division and
  // the state equation leave the inner loop.
  const double* V = volume_.data();
  const double* P = pressure_.data();
  const bool tilde = t.tildeU != nullptr, moved = t.latticeTrace > 0;
  cells_.forEachParticle([&](std::size_t i) {
    const double ui = s.u[i], vi = s.v[i], rhoi = s.rho[i];
    const double pi = t.ownPressure * P[i];
    RateSums sums;
    const double tui = tilde ? t.tildeU[i] : 0.0, tvi = tilde ? t.tildeV[i] : 0.0;
    std::uint64_t count = 0;
    cells_.forNeighbours(i, s.x, s.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      ++count;
      const double dist = std::sqrt(r2);
      const double f = kernel_.gradientOverR(dist) * V[j];
      const double gx = dx * f, gy = dy * f;  // grad_i W_ij V_j
      const double du = s.u[j] - ui, dv = s.v[j] - vi;
      sums.g.add(du, dv, gx, gy, dx, dy);
      if (tilde) {
        const double dtu = t.tildeU[j] - tui, dtv = t.tildeV[j] - tvi;
        sums.aux += dtu * gx;
        sums.auy += dtu * gy;
        sums.avx += dtv * gx;
        sums.avy += dtv * gy;
      }
      if constexpr (Shifting) {
        sums.grx += (s.rho[j] - rhoi) * gx;
        sums.gry += (s.rho[j] - rhoi) * gy;
      }
      const double pij = pi + P[j];
      sums.ax -= pij * gx;
      sums.ay -= pij * gy;
      if constexpr (Viscous) {
        const double q = dist * invH, tw = 1.0 - 0.5 * q, t1 = std::max(0.0, 1.0 - M_SQRT1_2 * q);
        double kv = viscousWide_ * tw * tw * tw + viscousNarrow_ * t1 * t1 * t1;
        if (viscousQuarter_ != 0) {
          const double t2 = std::max(0.0, 1.0 - q);
          kv += viscousQuarter_ * t2 * t2 * t2;
        }
        kv *= V[j];
        sums.vx += du * kv;
        sums.vy += dv * kv;
        if (moved) {  // the first moment, for moved particles' own viscous sums
          sums.mx += dx * kv;
          sums.my += dy * kv;
        }
      }
      if constexpr (Diffusion == DensityDiffusion::MolteniColagrossi) {
        sums.diff -= 2.0 * (s.rho[j] - rhoi) * f;  // psi_ij . grad W V_j, r_ji . r_ij = -r^2
      } else if constexpr (Diffusion == DensityDiffusion::Antuono) {
        sums.diff -= 2.0 * (s.rho[j] - rhoi) * f + (gradRhoX_[i] + gradRhoX_[j]) * gx +
                     (gradRhoY_[i] + gradRhoY_[j]) * gy;
      }
    });
    pairs[i] = count;
    if (!tilde) {
      sums.aux = sums.g.gux;
      sums.auy = sums.g.guy;
      sums.avx = sums.g.gvx;
      sums.avy = sums.g.gvy;
    }
    const ParticleRate q = t.renormalised
                               ? finish<true>(sums, t, i, ui, vi, rhoi)
                               : finish<false>(sums, t, i, ui, vi, rhoi);
    r.rho[i] = q.rho;
    r.u[i] = q.u;
    r.v[i] = q.v;
    r.x[i] = q.x;
    r.y[i] = q.y;
  });
  for (std::uint64_t c : pairs) pairs_ += c;
}

template <bool Shifting>
void Solver::dispatch(const kernels::RateTerms& t, const Particles& s, Rate& r) {
  using D = DensityDiffusion;
  if (t.viscous) {
    if (t.diffusion == D::None) pairLoop<true, D::None, Shifting>(s, t, r);
    if (t.diffusion == D::MolteniColagrossi)
      pairLoop<true, D::MolteniColagrossi, Shifting>(s, t, r);
    if (t.diffusion == D::Antuono) pairLoop<true, D::Antuono, Shifting>(s, t, r);
  } else {
    if (t.diffusion == D::None) pairLoop<false, D::None, Shifting>(s, t, r);
    if (t.diffusion == D::MolteniColagrossi)
      pairLoop<false, D::MolteniColagrossi, Shifting>(s, t, r);
    if (t.diffusion == D::Antuono) pairLoop<false, D::Antuono, Shifting>(s, t, r);
  }
}

}  // namespace wctgv::sph
