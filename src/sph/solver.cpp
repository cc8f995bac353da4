#include "sph/solver.hpp"

#include <algorithm>
#include <cmath>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "sph/laplacian_fit.hpp"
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
  double filterWide = 0, filterNarrow = 0, filterQuarter = 0;  // the filter's part alone
  if (nuF > 0 && scene.sph.filterOrder == FilterOrder::Fourth) {
    // nu <lap u> - nu_f (L_h / b - L_{h/sqrt2} / b1) u, nu_f = beta U0 h: with L_h / b =
    // 2 sum u_ji wide t^3 V_j and L_{h/sqrt2} / b1 = -sum u_ji narrow t1^3 V_j, one sum of
    // u_ji [(-2 nu - 2 nu_f) wide t^3 + (-2 nu - nu_f) narrow t1^3] V_j.
    filterWide = viscousWide_ * -2.0 * nuF;
    filterNarrow = viscousNarrow_ * -nuF;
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
    filterWide = -2.0 * nuF * G / b;
    filterNarrow = -8.0 * nuF * an * G / b1;
    filterQuarter = viscousQuarter_;
  }
  if (!eulerian()) {
    // Moved particles: nu lap u is the fit's (laplacian_fit.hpp), with Richardson's kernel as its
    // test function (on the lattice the fit is that kernel's sum over its own second moment, the
    // lattice scheme's Laplacian), and the filter's sums are less the fitted quadratic's; the
    // folded sums keep the filter's part alone.
    fitWide_ = -G / b;
    fitNarrow_ = 8.0 * G / b1;
    if (nu_ > 0 || nuF > 0) fitMoments_.assign(fit::momentCount * count, 0.0);
    viscousWide_ = filterWide;
    viscousNarrow_ = filterNarrow;
    viscousQuarter_ = filterQuarter;
    viscousFactor_ = 1.0;
    viscous_ = nuF > 0;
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

std::size_t Solver::bytes() const {
  std::size_t doubles = 0;
  for (const Particles* q : {&p_, &stage_, &next_})
    doubles += q->x.capacity() + q->y.capacity() + q->u.capacity() + q->v.capacity() +
               q->rho.capacity() + q->m.capacity();
  for (const Rate* q : {&k_, &acc_})
    doubles +=
        q->x.capacity() + q->y.capacity() + q->u.capacity() + q->v.capacity() + q->rho.capacity();
  for (const auto* a : {&gradRhoX_, &gradRhoY_, &volume_, &pressure_, &lapRho_, &shiftU_, &shiftV_,
                        &lapU_, &lapV_, &tildeU_, &tildeV_, &fitMoments_})
    doubles += a->capacity();
  doubles += scratch_.capacity() + renormalisation_.capacity() + sums_.capacity();
  return doubles * sizeof(double) + pairsPerParticle_.capacity() * sizeof(std::uint64_t) +
         ids_.capacity() * sizeof(std::int32_t) + list_.bytes();
}

const char* Solver::instructionSet() const {
  return kernels::best().isa;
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
