#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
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

Solver::Solver(const Scene& scene)
    : scene_(scene), kernel_(scene.sph.hOverDx / scene.cells), cells_(kernel_.radius()) {
  scene_.validate();
  const auto n = static_cast<std::size_t>(scene.cells);
  const double dx = 1.0 / scene.cells;
  const std::size_t count = n * n;
  resize(count, p_.x, p_.y, p_.u, p_.v, p_.rho);
  p_.m.assign(count, 0.0);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      p_.x[j * n + i] = (static_cast<double>(i) + 0.5) * dx;
      p_.y[j * n + i] = (static_cast<double>(j) + 0.5) * dx;
    }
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
  pairsPerParticle_.assign(count, 0);
  volume_.assign(count, 0.0);
  pressure_.assign(count, 0.0);
  resize(count, k_.x, k_.y, k_.u, k_.v, k_.rho);
  resize(count, acc_.x, acc_.y, acc_.u, acc_.v, acc_.rho);
  if (scene.sph.diffusion == DensityDiffusion::Antuono && scene.sph.delta > 0) {
    gradRhoX_.assign(count, 0.0);
    gradRhoY_.assign(count, 0.0);
  }
}

void Solver::densityGradients(const Particles& s) {
  const double R2 = kernel_.radius() * kernel_.radius();
  cells_.forEachParticle([&](std::size_t i) {
    RenormalisationMatrix b;
    double gx = 0, gy = 0;
    cells_.forNeighbours(i, s.x, s.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      const double f = kernel_.gradientOverR(std::sqrt(r2)) * s.m[j] / s.rho[j];
      const double wx = dx * f, wy = dy * f;  // grad_i W_ij V_j
      b.add(wx, wy, dx, dy);
      gx += (s.rho[j] - s.rho[i]) * wx;
      gy += (s.rho[j] - s.rho[i]) * wy;
    });
    // <grad rho>^L = B^-1 sum (rho_j - rho_i) grad W V_j: exact for linear fields.
    b.solve(gx, gy, gradRhoX_[i], gradRhoY_[i]);
  });
}

template <bool Viscous, DensityDiffusion Diffusion, bool Renormalised>
void Solver::pairLoop(const Particles& s, Rate& r) {
  const double R2 = kernel_.radius() * kernel_.radius();
  const double K = 8.0 * nu_;  // 2 (d + 2) nu
  const double diffusion = scene_.sph.delta * kernel_.h() * c0_;
  std::vector<std::uint64_t>& pairs = pairsPerParticle_;
  // Per-particle volume and pressure once per evaluation, not once per pair: the division and
  // the state equation leave the inner loop.
  const double* V = volume_.data();
  const double* P = pressure_.data();
  cells_.forEachParticle([&](std::size_t i) {
    const double ui = s.u[i], vi = s.v[i], rhoi = s.rho[i];
    const double pi = P[i];
    double div = 0, ax = 0, ay = 0, vx = 0, vy = 0, diff = 0;
    VelocityGradient gradient;  // the renormalised divergence's sums
    std::uint64_t count = 0;
    cells_.forNeighbours(i, s.x, s.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      ++count;
      const double f = kernel_.gradientOverR(std::sqrt(r2)) * V[j];
      const double gx = dx * f, gy = dy * f;  // grad_i W_ij V_j
      const double du = s.u[j] - ui, dv = s.v[j] - vi;
      if constexpr (Renormalised) {
        gradient.add(du, dv, gx, gy, dx, dy);
      } else {
        div += du * gx + dv * gy;
      }
      const double pij = pi + P[j];
      ax -= pij * gx;
      ay -= pij * gy;
      if constexpr (Viscous) {
        const double piij = -(du * dx + dv * dy) / r2;  // u_ji . r_ji / |r_ji|^2
        vx += piij * gx;
        vy += piij * gy;
      }
      if constexpr (Diffusion == DensityDiffusion::MolteniColagrossi) {
        diff -= 2.0 * (s.rho[j] - rhoi) * f;  // psi_ij . grad W V_j, r_ji . r_ij = -r^2
      } else if constexpr (Diffusion == DensityDiffusion::Antuono) {
        diff -= 2.0 * (s.rho[j] - rhoi) * f + (gradRhoX_[i] + gradRhoX_[j]) * gx +
                (gradRhoY_[i] + gradRhoY_[j]) * gy;
      }
    });
    pairs[i] = count;
    if constexpr (Renormalised) div = gradient.divergence();
    r.rho[i] = -rhoi * div + diffusion * diff;
    r.u[i] = (ax + K * vx) / rhoi;
    r.v[i] = (ay + K * vy) / rhoi;
    r.x[i] = ui;
    r.y[i] = vi;
  });
  for (std::uint64_t c : pairs) pairs_ += c;
}

void Solver::rates(const Particles& s, Rate& r) {
  cells_.build(s.x, s.y);
  const double c2 = c0_ * c0_;
  const auto n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    volume_[i] = s.m[i] / s.rho[i];
    pressure_[i] = c2 * (s.rho[i] - 1.0);
  }
  const bool viscous = nu_ > 0;
  const DensityDiffusion d = scene_.sph.delta > 0 ? scene_.sph.diffusion : DensityDiffusion::None;
  if (d == DensityDiffusion::Antuono) densityGradients(s);
  // Each combination is its own loop: an inviscid or diffusion-free scene pays nothing for them.
  if (scene_.sph.continuity == Continuity::Renormalised)
    dispatch<true>(viscous, d, s, r);
  else
    dispatch<false>(viscous, d, s, r);
}

template <bool Renormalised>
void Solver::dispatch(bool viscous, DensityDiffusion d, const Particles& s, Rate& r) {
  using D = DensityDiffusion;
  if (viscous) {
    if (d == D::None) pairLoop<true, D::None, Renormalised>(s, r);
    if (d == D::MolteniColagrossi) pairLoop<true, D::MolteniColagrossi, Renormalised>(s, r);
    if (d == D::Antuono) pairLoop<true, D::Antuono, Renormalised>(s, r);
  } else {
    if (d == D::None) pairLoop<false, D::None, Renormalised>(s, r);
    if (d == D::MolteniColagrossi) pairLoop<false, D::MolteniColagrossi, Renormalised>(s, r);
    if (d == D::Antuono) pairLoop<false, D::Antuono, Renormalised>(s, r);
  }
}

void Solver::derivatives(std::vector<double>& drho, std::vector<double>& du,
                         std::vector<double>& dv) {
  rates(p_, k_);
  drho = k_.rho;
  du = k_.u;
  dv = k_.v;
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
                           ", particle " + std::to_string(i);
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

void Solver::shift() {
  // delta-plus-SPH shifting: dr_i = -C h^2 sum_j [1 + R (W_ij / W(dx))^n] grad_i W_ij V_j,
  // C = 4 courant Ma (Sun et al. 2017, (2h)^2 CFL Ma), bounded by 0.1 dx per step.
  cells_.build(p_.x, p_.y);
  const double R2 = kernel_.radius() * kernel_.radius(), h = kernel_.h();
  const double dx0 = 1.0 / scene_.cells, w0 = kernel_.value(dx0);
  const double C = 4.0 * h * h * scene_.sph.courant * scene_.scales.mach;
  const double bound = 0.1 * dx0, R = scene_.sph.shiftR, n = scene_.sph.shiftN;
  cells_.forEachParticle([&](std::size_t i) {
    double sx = 0, sy = 0;
    cells_.forNeighbours(i, p_.x, p_.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      const double r = std::sqrt(r2);
      const double f = (1.0 + R * std::pow(kernel_.value(r) / w0, n)) * kernel_.gradientOverR(r) *
                       p_.m[j] / p_.rho[j];
      sx += dx * f;
      sy += dy * f;
    });
    double ddx = -C * sx, ddy = -C * sy;
    const double len = std::sqrt(ddx * ddx + ddy * ddy);
    if (len > bound) {
      ddx *= bound / len;
      ddy *= bound / len;
    }
    next_.x[i] = p_.x[i] + ddx;
    next_.y[i] = p_.y[i] + ddy;
  });
  for (std::size_t i = 0; i < p_.size(); ++i) {
    p_.x[i] = next_.x[i] - std::floor(next_.x[i]);
    p_.y[i] = next_.y[i] - std::floor(next_.y[i]);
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
#pragma omp parallel for schedule(static)
    for (long li = 0; li < static_cast<long>(n); ++li) {
      const auto i = static_cast<std::size_t>(li);
      next_.x[i] -= std::floor(next_.x[i]);
      next_.y[i] -= std::floor(next_.y[i]);
    }
    check(next_, t_ + dt);  // on failure p_ still holds the last good state
    std::swap(p_.x, next_.x);
    std::swap(p_.y, next_.y);
    std::swap(p_.u, next_.u);
    std::swap(p_.v, next_.v);
    std::swap(p_.rho, next_.rho);
    ++steps_;
    t_ = tEnd - static_cast<double>(steps - step - 1) * dt;
    if (scene_.sph.shifting) shift();
    if (onStep) onStep();
  }
  t_ = tEnd;
}

}  // namespace wctgv::sph
