#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "sph/lattice.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/rate_finish.hpp"
#include "sph/renormalisation.hpp"

namespace wctgv::sph {
namespace {

void resize(std::size_t n, std::vector<double>& a, std::vector<double>& b, std::vector<double>& c,
            std::vector<double>& d, std::vector<double>& e) {
  a.assign(n, 0.0);
  b.assign(n, 0.0);
  c.assign(n, 0.0);
  d.assign(n, 0.0);
  e.assign(n, 0.0);
}

}  // namespace

// The shifting velocity is at most U0 / 2 (Sun et al. 2019), in both engines.
constexpr double shiftBound = 0.5;

// The neighbour list's skin: a particle moves at most ~1.5 U0 dt = 0.07 h a step, so the list is
// rebuilt every one or two steps; a thinner skin leaves fewer particles beyond the radius in the
// ranges, which saves more than the rebuilds cost (docs/performance.md).
constexpr double skinOverH = 0.125;

Solver::Solver(const Scene& scene, Engine engine)
    : scene_(scene),
      kernel_(scene.sph.hOverDx / scene.cells),
      engine_(engine),
      cells_(kernel_.radius()),
      list_(kernel_.radius(), skinOverH * kernel_.h()) {
  scene_.validate();
  const auto n = static_cast<std::size_t>(scene.cells);
  const double dx = 1.0 / scene.cells;
  const std::size_t count = n * n;
  resize(count, p_.x, p_.y, p_.u, p_.v, p_.rho);
  p_.m.assign(count, 0.0);
  latticePositions(scene.cells, scene.sph.disorder, static_cast<std::uint64_t>(scene.sph.seed),
                   p_.x, p_.y);
  const analytic::Solution exact(analytic::Parameters{
      scene.scales.eps(), scene.scales.nu(), analytic::ViscousForm::D, scene.initialState});
  exact.evaluate(0.0, p_.x.data(), p_.y.data(), count,
                 {p_.u.data(), p_.v.data(), nullptr, p_.rho.data(), nullptr});
  for (std::size_t k = 0; k < count; ++k) p_.m[k] = p_.rho[k] * dx * dx;

  c0_ = 1.0 / scene.scales.mach;
  nu_ = scene.scales.nu();
  const double h = kernel_.h();
  double dt = scene.sph.courant * h / (c0_ + 1.0);
  if (nu_ > 0) dt = std::min(dt, 0.125 * h * h / nu_);
  dt_ = scene.writeInterval / std::ceil(scene.writeInterval / dt - 1e-9);

  stage_ = p_;
  next_ = p_;
  ids_.resize(count);
  for (std::size_t k = 0; k < count; ++k) ids_[k] = static_cast<std::int32_t>(k);
  pairsPerParticle_.assign(count, 0);
  volume_.assign(count, 0.0);
  pressure_.assign(count, 0.0);
  resize(count, k_.x, k_.y, k_.u, k_.v, k_.rho);
  resize(count, acc_.x, acc_.y, acc_.u, acc_.v, acc_.rho);
  // The fourth-order pressure gradient. On the lattice the momentum's pressure sum acts on a
  // mode of wavenumber k as b (1 - k^2 M4 / (6 b)) grad p, b = -sum x^2 (1/r) dW/dr dx^2 and
  // M4 = -sum x^4 (1/r) dW/dr dx^2 (0.96% at 100^2, h/dx 2: the O((kh)^2) smoothing error that
  // radiates sound from t = 0), and Brookshaw's Laplacian as -b k^2. So the sum taken of
  // p~ = p - a lap p with a = M4 / (6 b^2), divided by b (B^-1 on the lattice), leaves
  // O((kh)^4).
  //
  // The viscous Laplacian likewise: Morris' sum with W_h has an O((kh)^2) smoothing error
  // (-0.95% on the vortex at 50^2), Richardson's 2 L(h/sqrt2) / b1 - L(h) / b, each sum
  // normalised by its kernel's b on the lattice, leaves O((kh)^4) (-1.8e-4 at 50^2).
  const WendlandC2 narrow(h / std::sqrt(2.0)), quarter(h / 2.0);
  double b = 0, b1 = 0, b2 = 0, m4 = 0, m41 = 0, m42 = 0;
  const int m = static_cast<int>(std::ceil(kernel_.radius() / dx));
  for (int j = -m; j <= m; ++j)
    for (int i = -m; i <= m; ++i) {
      const double x = i * dx, r = std::hypot(x, j * dx);
      const double g = kernel_.gradientOverR(r) * dx * dx;
      const double g1 = narrow.gradientOverR(r) * dx * dx, g2 = quarter.gradientOverR(r) * dx * dx;
      b -= x * x * g;
      b1 -= x * x * g1;
      b2 -= x * x * g2;
      m4 -= x * x * x * x * g;
      m41 -= x * x * x * x * g1;
      m42 -= x * x * x * x * g2;
    }
  // Moved particles take every normalisation on their own neighbourhood (the lattice's b scaled by
  // tr B_i / tr B_lattice, first moments subtracted): the constants below are the lattice's.
  if (!eulerian()) latticeTrace_ = 2.0 * b;
  if (scene.sph.pressureGradient == PressureGradient::Consistent && scene.sph.deconvolution) {
    deconvolution_ = m4 / (6.0 * b * b) * c0_ * c0_;
    lapRho_.assign(count, 0.0);
  }
  // (1/r) dW/dr is G t^3 for W_h (t = 1 - q/2), 4 G t1^3 for W_{h/sqrt2} (t1 = 1 - q/sqrt2) and
  // 16 G t2^3 for W_{h/2} (t2 = 1 - q).
  const double G = -5.0 * 7.0 / (4.0 * M_PI * h * h * h * h);
  pairKernel_ =
      kernels::Kernel{kernel_.radius() * kernel_.radius(), 1.0 / h, G, 7.0 / (4.0 * M_PI * h * h)};
  viscousWide_ = -G / b;
  viscousNarrow_ = 2.0 * 4.0 * G / b1;
  viscousFactor_ = -2.0 * nu_;
  viscous_ = nu_ > 0;
  const double nuF = scene.sph.filter * h;
  if (nuF > 0 && scene.sph.filterOrder == FilterOrder::Fourth) {
    // nu <lap u> - nu_f (L_h / b - L_{h/sqrt2} / b1) u, nu_f = beta U0 h: with L_h / b =
    // 2 sum u_ji wide t^3 V_j and L_{h/sqrt2} / b1 = -sum u_ji narrow t1^3 V_j, one sum of
    // u_ji [(-2 nu - 2 nu_f) wide t^3 + (-2 nu - nu_f) narrow t1^3] V_j.
    viscousWide_ *= -2.0 * nu_ - 2.0 * nuF;
    viscousNarrow_ *= -2.0 * nu_ - nuF;
    viscousFactor_ = 1.0;
    viscous_ = true;
  } else if (nuF > 0) {
    // nu <lap u> + nu_f (L_h / b + a_n L_{h/sqrt2} / b1 + a_q L_{h/2} / b2) u. On the lattice
    // L_s / b_s acts on a mode as -k^2 (1 - k^2 M4_s / (12 b_s) + O(k^4)): a_n and a_q cancel the
    // k^2 and the k^4 terms, so the filter is O(h^5 k^6) on the resolved flow; it is <= 0 on
    // every lattice mode (a damping) and reaches 2 to 3 times the fourth-order filter's at the
    // 2 dx modes. L_s / b_s = -2 sum u_ji g_s V_j / b_s, g_s = (1/r) dW_s/dr.
    const double rh = m4 / b, rn = m41 / b1, rq = m42 / b2;
    const double an = (rq - rh) / (rn - rq),
                 aq = -1.0 - an;  // 1 + an + aq = 0 = rh + an rn + aq rq
    viscousWide_ = 2.0 * nu_ * G / b - 2.0 * nuF * G / b;
    viscousNarrow_ = -16.0 * nu_ * G / b1 - 8.0 * nuF * an * G / b1;
    viscousQuarter_ = -32.0 * nuF * aq * G / b2;
    viscousFactor_ = 1.0;
    viscous_ = true;
  }
  if (scene.sph.shifting || scene.sph.motion == ParticleMotion::Eulerian) {
    shiftU_.assign(count, 0.0);
    shiftV_.assign(count, 0.0);
    if (eulerian() && scene.sph.deconvolveAdvection && deconvolution_ > 0)
      for (std::vector<double>* a : {&lapU_, &lapV_, &tildeU_, &tildeV_}) a->assign(count, 0.0);
  }
  if (scene.sph.diffusion == DensityDiffusion::Antuono && scene.sph.delta > 0) {
    gradRhoX_.assign(count, 0.0);
    gradRhoY_.assign(count, 0.0);
  }
}

void Solver::densityGradients(const Particles& s) {
  const double R2 = kernel_.radius() * kernel_.radius();
  const bool gradient = !gradRhoX_.empty(), laplacian = !lapRho_.empty();
  const bool velocity = !lapU_.empty();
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
      mx += wx;
      my += wy;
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

template <bool Viscous, DensityDiffusion Diffusion, bool Shifting>
void Solver::pairLoop(const Particles& s, const kernels::RateTerms& t, Rate& r) {
  const double R2 = kernel_.radius() * kernel_.radius();
  const double invH = 1.0 / kernel_.h();
  std::vector<std::uint64_t>& pairs = pairsPerParticle_;
  // Per-particle volume and pressure once per evaluation, not once per pair: the division and
  // the state equation leave the inner loop.
  const double* V = volume_.data();
  const double* P = pressure_.data();
  const bool tilde = t.tildeU != nullptr;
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
        sums.mx += dx * kv;
        sums.my += dy * kv;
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
                               ? finishRates<true>(sums, t, i, ui, vi, rhoi, nullptr, nullptr)
                               : finishRates<false>(sums, t, i, ui, vi, rhoi, nullptr, nullptr);
    r.rho[i] = q.rho;
    r.u[i] = q.u;
    r.v[i] = q.v;
    r.x[i] = q.x;
    r.y[i] = q.y;
  });
  for (std::uint64_t c : pairs) pairs_ += c;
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

const Particles& Solver::particles() const {
  if (engine_ == Engine::Reference) return p_;
  const std::size_t n = p_.size();
  for (std::vector<double>* a : {&out_.x, &out_.y, &out_.u, &out_.v, &out_.rho, &out_.m})
    a->resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(ids_[k]);
    out_.x[i] = p_.x[k] - std::floor(p_.x[k]);  // wrapped into the square at a build only
    out_.y[i] = p_.y[k] - std::floor(p_.y[k]);
    out_.u[i] = p_.u[k];
    out_.v[i] = p_.v[k];
    out_.rho[i] = p_.rho[k];
    out_.m[i] = p_.m[k];
  }
  return out_;
}

void Solver::setState(const Particles& state) {
  if (steps_ > 0) throw UsageError("sph: the state can be set only before the first step");
  if (state.size() != p_.size())
    throw UsageError("sph: a state of " + std::to_string(state.size()) + " particles for " +
                     std::to_string(p_.size()));
  for (std::size_t k = 0; k < p_.size(); ++k) {
    const auto i = static_cast<std::size_t>(ids_[k]);
    p_.x[k] = state.x[i];
    p_.y[k] = state.y[i];
    p_.u[k] = state.u[i];
    p_.v[k] = state.v[i];
    p_.rho[k] = state.rho[i];
    p_.m[k] = state.m[i];
  }
  stage_ = p_;
  next_ = p_;
}

void Solver::reorder(const std::vector<std::int32_t>& order) {
  const auto n = static_cast<long>(order.size());
  scratch_.resize(order.size());
  auto permute = [&](std::vector<double>& a) {
    if (a.empty()) return;
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k)
      scratch_[static_cast<std::size_t>(k)] = a[static_cast<std::size_t>(order[k])];
    a.swap(scratch_);
  };
  for (Particles* q : {&p_, &stage_})
    for (std::vector<double>* a : {&q->x, &q->y, &q->u, &q->v, &q->rho, &q->m}) permute(*a);
  for (std::vector<double>* a : {&acc_.x, &acc_.y, &acc_.u, &acc_.v, &acc_.rho, &shiftU_, &shiftV_})
    permute(*a);
  std::vector<std::int32_t> ids(ids_.size());
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = ids_[static_cast<std::size_t>(order[k])];
  ids_.swap(ids);
}

std::size_t Solver::bytes() const {
  std::size_t doubles = 0;
  for (const Particles* q : {&p_, &stage_, &next_})
    doubles += q->x.capacity() + q->y.capacity() + q->u.capacity() + q->v.capacity() +
               q->rho.capacity() + q->m.capacity();
  for (const Rate* q : {&k_, &acc_})
    doubles +=
        q->x.capacity() + q->y.capacity() + q->u.capacity() + q->v.capacity() + q->rho.capacity();
  for (const auto* a : {&gradRhoX_, &gradRhoY_, &volume_, &pressure_, &lapRho_, &shiftU_, &shiftV_,
                        &lapU_, &lapV_, &tildeU_, &tildeV_})
    doubles += a->capacity();
  doubles += scratch_.capacity() + renormalisation_.capacity() + sums_.capacity();
  return doubles * sizeof(double) + pairsPerParticle_.capacity() * sizeof(std::uint64_t) +
         ids_.capacity() * sizeof(std::int32_t) + list_.bytes();
}

const char* Solver::instructionSet() const {
  return kernels::best().isa;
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
                            viscous_ ? latticeTrace_ : 0.0};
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

void Solver::rates(const Particles& s, Rate& r) {
  if (engine_ == Engine::Vector)
    vectorRates(s, r);
  else
    referenceRates(s, r);
  if (scene_.sph.holdVolume) holdVolume(s, r);
}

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

void Solver::vectorRates(const Particles& s, Rate& r) {
  if (list_.due(s.x, s.y)) {
    // The vector engine's positions are wrapped into the square only here (the list's ranges
    // name each neighbour's periodic image until the next build): s's and, by the same whole
    // periods, the step's base p_'s, so that the later stages stay continuous with s.
    Particles& stage = &s == &p_ ? p_ : stage_;
    const auto count = static_cast<long>(s.size());
    const bool base = &s != &p_;
#pragma omp parallel for schedule(static)
    for (long li = 0; li < count; ++li) {
      const auto i = static_cast<std::size_t>(li);
      const double mx = std::floor(stage.x[i]), my = std::floor(stage.y[i]);
      stage.x[i] = std::min(1.0, stage.x[i] - mx);
      stage.y[i] = std::min(1.0, stage.y[i] - my);
      if (base) {
        p_.x[i] -= mx;
        p_.y[i] -= my;
      }
    }
    // reorder() moves s with the rest.
    reorder(list_.sort(s.x, s.y));
    list_.build(s.x, s.y);
  }
  stageFields(s);
  const kernels::Table& k = kernels::best();
  const std::size_t count = s.size();
  const std::size_t stride = kernels::scratchStride(count);
  const std::size_t scratch = kernels::scratchSlots * stride;
  if (sums_.size() != scratch) sums_.assign(scratch, 0.0);
  const kernels::Scratch sc{sums_.data(), stride};
  const kernels::Fields f{s.x.data(),   s.y.data(),     s.u.data(),      s.v.data(),
                          s.rho.data(), volume_.data(), pressure_.data()};
  const kernels::Neighbours nb = neighbours();
  const kernels::Kernel& w = pairKernel_;
  const DensityDiffusion d = diffusion();
  const bool shiftNow = shiftsNow(s);
  const kernels::Shifting shift{scene_.sph.shiftStrength * kernel_.h(),
                                scene_.sph.shiftR,
                                scene_.sph.shiftN,
                                kernel_.value(1.0 / scene_.cells),
                                shiftBound,
                                shiftU_.data(),
                                shiftV_.data()};
  bool shifted = false;
  if (d == DensityDiffusion::Antuono || deconvolution_ > 0) {
    const bool grad = d == DensityDiffusion::Antuono;
    renormalisation_.resize(3 * count);
    k.densityDerivatives(count, f, nb, w, grad ? gradRhoX_.data() : nullptr,
                         grad ? gradRhoY_.data() : nullptr,
                         deconvolution_ > 0 ? lapRho_.data() : nullptr, renormalisation_.data(),
                         shiftNow ? &shift : nullptr, lapU_.empty() ? nullptr : lapU_.data(),
                         lapV_.empty() ? nullptr : lapV_.data(), latticeTrace_, sc);
    shifted = shiftNow;
  }
  deconvolve(s);
  if (shiftNow && !shifted)
    k.shiftingVelocity(count, f, nb, w, shift.C, shift.R, shift.e, shift.w0, shift.bound, shift.su,
                       shift.sv);
  k.rates(count, f, nb, w, rateTerms(),
          kernels::Rates{r.rho.data(), r.u.data(), r.v.data(), r.x.data(), r.y.data(),
                         pairsPerParticle_.data()},
          sc);
  for (std::uint64_t c : pairsPerParticle_) pairs_ += c;
}

kernels::Neighbours Solver::neighbours() const {
  return kernels::Neighbours{
      list_.count().data(), list_.ranges().data(), static_cast<std::size_t>(list_.stride()),
      list_.images(),       list_.blocks().data(), static_cast<int>(list_.blocks().size()) - 1};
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

void Solver::derivatives(std::vector<double>& drho, std::vector<double>& du,
                         std::vector<double>& dv) {
  rates(p_, k_);
  const std::size_t n = p_.size();
  drho.resize(n);
  du.resize(n);
  dv.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(ids_[k]);
    drho[i] = k_.rho[k];
    du[i] = k_.u[k];
    dv[i] = k_.v[k];
  }
}

void Solver::check(const Particles& s, double t) const {
  const double band = scene_.sph.densityBand;
  auto good = [&s, band](std::size_t i) {
    return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.u[i]) &&
           std::isfinite(s.v[i]) && std::abs(s.rho[i] - 1.0) <= band;  // false for NaN rho too
  };
  // The scan runs on all threads; only a failure is looked at again, serially.
  const auto n = static_cast<long>(s.size());
  long bad = 0;
#pragma omp parallel for schedule(static) reduction(+ : bad)
  for (long i = 0; i < n; ++i) bad += good(static_cast<std::size_t>(i)) ? 0 : 1;
  if (bad == 0) return;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (good(i)) continue;
    const bool finite = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && std::isfinite(s.u[i]) &&
                        std::isfinite(s.v[i]) && std::isfinite(s.rho[i]);
    // Only a failing particle pays for its message.
    const std::string at = "sph: t = " + shortestText(t) + ", step " + std::to_string(steps_ + 1) +
                           ", particle " + std::to_string(ids_[i]);
    if (!finite)
      throw NumericalError(at + ": NaN or Inf (x " + shortestText(s.x[i]) + ", y " +
                               shortestText(s.y[i]) + ", u " + shortestText(s.u[i]) + ", v " +
                               shortestText(s.v[i]) + ", rho " + shortestText(s.rho[i]) + ")",
                           t);
    throw NumericalError(at + " at (" + shortestText(s.x[i]) + ", " + shortestText(s.y[i]) +
                             "): rho = " + shortestText(s.rho[i]) + " is outside [" +
                             shortestText(1 - band) + ", " + shortestText(1 + band) + "]",
                         t);
  }
}

void Solver::advance(double tEnd, const std::function<void()>& onStep) {
  const double remaining = (tEnd - t_) / dt_;
  const long steps = std::lround(remaining);
  if (std::abs(remaining - static_cast<double>(steps)) > 1e-6)
    throw UsageError("sph: " + shortestText(tEnd) + " is not a whole number of steps of " +
                     shortestText(dt_) + " from t = " + shortestText(t_));
  const std::size_t n = p_.size();
  const double dt = dt_;
  auto axpy = [n](Particles& out, const Particles& base, double a, const Rate& k) {
#pragma omp parallel for schedule(static)
    for (long li = 0; li < static_cast<long>(n); ++li) {
      const auto i = static_cast<std::size_t>(li);
      out.x[i] = base.x[i] + a * k.x[i];
      out.y[i] = base.y[i] + a * k.y[i];
      out.u[i] = base.u[i] + a * k.u[i];
      out.v[i] = base.v[i] + a * k.v[i];
      out.rho[i] = base.rho[i] + a * k.rho[i];
    }
  };
  auto accumulate = [n](Rate& acc, const Rate& k, double w, bool first) {
#pragma omp parallel for schedule(static)
    for (long li = 0; li < static_cast<long>(n); ++li) {
      const auto i = static_cast<std::size_t>(li);
      acc.x[i] = (first ? 0.0 : acc.x[i]) + w * k.x[i];
      acc.y[i] = (first ? 0.0 : acc.y[i]) + w * k.y[i];
      acc.u[i] = (first ? 0.0 : acc.u[i]) + w * k.u[i];
      acc.v[i] = (first ? 0.0 : acc.v[i]) + w * k.v[i];
      acc.rho[i] = (first ? 0.0 : acc.rho[i]) + w * k.rho[i];
    }
  };
  for (long step = 0; step < steps; ++step) {
    rates(p_, k_);
    accumulate(acc_, k_, 1.0, true);
    axpy(stage_, p_, 0.5 * dt, k_);
    rates(stage_, k_);
    accumulate(acc_, k_, 2.0, false);
    axpy(stage_, p_, 0.5 * dt, k_);
    rates(stage_, k_);
    accumulate(acc_, k_, 2.0, false);
    axpy(stage_, p_, dt, k_);
    rates(stage_, k_);
    accumulate(acc_, k_, 1.0, false);
    axpy(next_, p_, dt / 6.0, acc_);
    if (engine_ == Engine::Reference) {
#pragma omp parallel for schedule(static)
      for (long li = 0; li < static_cast<long>(n); ++li) {
        const auto i = static_cast<std::size_t>(li);
        next_.x[i] -= std::floor(next_.x[i]);
        next_.y[i] -= std::floor(next_.y[i]);
      }
    }
    check(next_, t_ + dt);  // on failure p_ still holds the last good state
    std::swap(p_.x, next_.x);
    std::swap(p_.y, next_.y);
    std::swap(p_.u, next_.u);
    std::swap(p_.v, next_.v);
    std::swap(p_.rho, next_.rho);
    ++steps_;
    t_ = tEnd - static_cast<double>(steps - step - 1) * dt;
    if (onStep) onStep();
  }
  t_ = tEnd;
}

}  // namespace wctgv::sph
