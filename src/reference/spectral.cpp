#include "reference/spectral.hpp"

#include <fftw3.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv::reference {
namespace {

using cplx = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
const cplx kI(0.0, 1.0);

double sinc(double z) {
  return std::abs(z) < 1e-8 ? 1.0 - z * z / 6.0 : std::sin(z) / z;
}

// The largest wavenumber the 2/3 rule keeps on N points: |k| < N/3, so that a product of three
// kept fields (rho |u|^2) has degree below N and grid sums integrate it exactly.
int keptModes(int n) {
  return (n - 1) / 3;
}

// A buffer FFTW can plan with (its own alignment), freed with it.
template <class T>
struct FftwBuffer {
  T* data = nullptr;
  explicit FftwBuffer(std::size_t n) : data(static_cast<T*>(fftw_malloc(n * sizeof(T)))) {
    if (!data) throw std::bad_alloc();
    std::fill(data, data + n, T{});
  }
  ~FftwBuffer() { fftw_free(data); }
  FftwBuffer(const FftwBuffer&) = delete;
  FftwBuffer& operator=(const FftwBuffer&) = delete;
};

// FFTW's planner is not thread-safe (fftw_execute is): runs in threads plan one at a time.
std::mutex& plannerMutex() {
  static std::mutex m;
  return m;
}

// The coefficient weight of the half plane kx >= 0 stored: kx > 0 stands for its conjugate too.
double halfPlaneWeight(int kx) {
  return kx == 0 ? 1.0 : 2.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Solver

struct Solver::Impl {
  analytic::Parameters par;
  int n, half, kmax;
  std::size_t real, spec;  // sizes of a grid and of its half spectrum
  // The offset of u and v in a state: spec rounded up so that each part keeps the alignment FFTW
  // planned with (an odd N x (N/2 + 1) would shift it by 16 bytes).
  std::size_t stride;
  std::vector<double> kx, ky, k2;  // per spectral index, times 2 pi
  std::vector<unsigned char> keep;
  // Grids: q, u, v, their derivatives, the forces; tendencies.
  FftwBuffer<double> gq, gu, gv, gux, guy, gvx, gvy, gfx, gfy, ghx, ghy, gqu, gqv;
  // Spectra: the state (q, u, v), a stage's input, its tendency, the RK4 sum; a scratch.
  FftwBuffer<cplx> state, stage, rate, sum, work, work2;
  fftw_plan forward = nullptr, backward = nullptr;
  double time = 0, dtMax = 0;
  long steps = 0;
  bool bad = false;

  Impl(const analytic::Parameters& p, const Options& o)
      : par(p),
        n(o.modes),
        half(o.modes / 2 + 1),
        kmax(keptModes(o.modes)),
        real(static_cast<std::size_t>(o.modes) * o.modes),
        spec(static_cast<std::size_t>(o.modes) * (o.modes / 2 + 1)),
        stride((spec + 3) / 4 * 4),
        gq(real),
        gu(real),
        gv(real),
        gux(real),
        guy(real),
        gvx(real),
        gvy(real),
        gfx(real),
        gfy(real),
        ghx(real),
        ghy(real),
        gqu(real),
        gqv(real),
        state(3 * stride),
        stage(3 * stride),
        rate(3 * stride),
        sum(3 * stride),
        work(spec),
        work2(spec) {
    auto* w = reinterpret_cast<fftw_complex*>(work.data);
    // Plans first: FFTW_MEASURE overwrites the arrays it plans with.
    const std::lock_guard<std::mutex> lock(plannerMutex());
    forward = fftw_plan_dft_r2c_2d(n, n, gq.data, w, FFTW_MEASURE);
    backward = fftw_plan_dft_c2r_2d(n, n, w, gq.data, FFTW_MEASURE);
    if (!forward || !backward) throw Error(ExitCode::Numerical, "reference: FFTW cannot plan");
    kx.resize(spec);
    ky.resize(spec);
    k2.resize(spec);
    keep.resize(spec);
    for (int j = 0; j < n; ++j) {
      const int kyj = j <= n / 2 ? j : j - n;
      for (int i = 0; i < half; ++i) {
        const std::size_t c = static_cast<std::size_t>(j) * half + i;
        kx[c] = kTwoPi * i;
        ky[c] = kTwoPi * kyj;
        k2[c] = kx[c] * kx[c] + ky[c] * ky[c];
        keep[c] = i <= kmax && std::abs(kyj) <= kmax;
      }
    }
    // The analytic state at t = 0 on the nodes i / N: a trigonometric polynomial of degree 4,
    // represented exactly.
    std::vector<double> nodes(n);
    for (int i = 0; i < n; ++i) nodes[i] = static_cast<double>(i) / n;
    std::vector<double> p0(real);
    analytic::Solution(par).evaluateGrid(0.0, nodes.data(), n, nodes.data(), n, 0.0, 0.0,
                                         {gu.data, gv.data, p0.data(), nullptr, nullptr});
    for (std::size_t c = 0; c < real; ++c) gq.data[c] = par.eps * p0[c];
    toSpectrum(gq.data, q(state.data));
    toSpectrum(gu.data, u(state.data));
    toSpectrum(gv.data, v(state.data));

    // The fastest linear rates: sound plus flow at the largest kept |k|, and viscous decay.
    const double kTop = kTwoPi * kmax;
    const double acoustic = std::sqrt(2.0) * kTop * (1.0 / std::sqrt(par.eps) + 1.5);
    const double viscous =
        (par.form == analytic::ViscousForm::N ? 4.0 / 3.0 : 1.0) * par.nu * 2.0 * kTop * kTop;
    dtMax = o.courant / (acoustic + viscous);
  }

  ~Impl() {
    const std::lock_guard<std::mutex> lock(plannerMutex());
    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
  }

  cplx* q(cplx* s) const { return s; }
  cplx* u(cplx* s) const { return s + stride; }
  cplx* v(cplx* s) const { return s + 2 * stride; }

  // The grid values of the spectrum coefficient(c), c an index of the half spectrum.
  template <class F>
  void toGrid(double* out, F coefficient) {
    for (std::size_t c = 0; c < spec; ++c) work.data[c] = coefficient(c);
    fftw_execute_dft_c2r(backward, reinterpret_cast<fftw_complex*>(work.data), out);
  }
  // The kept coefficients of a grid (normalised: toGrid of them gives the grid back).
  void toSpectrum(double* in, cplx* out) {
    fftw_execute_dft_r2c(forward, in, reinterpret_cast<fftw_complex*>(out));
    const double scale = 1.0 / static_cast<double>(real);
    for (std::size_t c = 0; c < spec; ++c) out[c] = keep[c] ? out[c] * scale : cplx(0.0);
  }

  // The time derivative of the state s into r.
  void tendency(cplx* s, cplx* r) {
    const cplx* Q = q(s);
    const cplx* U = u(s);
    const cplx* V = v(s);
    const double nu = par.nu, invEps = 1.0 / par.eps;
    const bool kinematic = par.form == analytic::ViscousForm::K;
    const double third = par.form == analytic::ViscousForm::N ? nu / 3.0 : 0.0;
    toGrid(gq.data, [&](std::size_t c) { return Q[c]; });
    toGrid(gu.data, [&](std::size_t c) { return U[c]; });
    toGrid(gv.data, [&](std::size_t c) { return V[c]; });
    toGrid(gux.data, [&](std::size_t c) { return kI * kx[c] * U[c]; });
    toGrid(guy.data, [&](std::size_t c) { return kI * ky[c] * U[c]; });
    toGrid(gvx.data, [&](std::size_t c) { return kI * kx[c] * V[c]; });
    toGrid(gvy.data, [&](std::size_t c) { return kI * ky[c] * V[c]; });
    // The viscous force; for D and N it joins -grad p and both are divided by rho.
    auto viscousX = [&](std::size_t c) {
      return -nu * k2[c] * U[c] - third * kx[c] * (kx[c] * U[c] + ky[c] * V[c]);
    };
    auto viscousY = [&](std::size_t c) {
      return -nu * k2[c] * V[c] - third * ky[c] * (kx[c] * U[c] + ky[c] * V[c]);
    };
    if (kinematic) {
      toGrid(gfx.data, [&](std::size_t c) { return -kI * kx[c] * invEps * Q[c]; });
      toGrid(gfy.data, [&](std::size_t c) { return -kI * ky[c] * invEps * Q[c]; });
      toGrid(ghx.data, viscousX);
      toGrid(ghy.data, viscousY);
    } else {
      toGrid(gfx.data, [&](std::size_t c) { return -kI * kx[c] * invEps * Q[c] + viscousX(c); });
      toGrid(gfy.data, [&](std::size_t c) { return -kI * ky[c] * invEps * Q[c] + viscousY(c); });
    }
    bool finite = true;
    for (std::size_t c = 0; c < real; ++c) {
      const double qc = gq.data[c], uc = gu.data[c], vc = gv.data[c];
      const double rho = 1.0 + qc;
      // Runaway growth: the flow starts at |u| <= 1 and only decays.
      finite = finite && rho > 0.0 && std::abs(uc) < 100.0 && std::abs(vc) < 100.0;
      const double ax = uc * gux.data[c] + vc * guy.data[c];
      const double ay = uc * gvx.data[c] + vc * gvy.data[c];
      double fx = gfx.data[c] / rho, fy = gfy.data[c] / rho;
      if (kinematic) {
        fx += ghx.data[c];
        fy += ghy.data[c];
      }
      gux.data[c] = fx - ax;  // the grids are free now: reuse them for the tendencies
      gvx.data[c] = fy - ay;
      gqu.data[c] = qc * uc;
      gqv.data[c] = qc * vc;
    }
    if (!finite) bad = true;
    toSpectrum(gux.data, u(r));
    toSpectrum(gvx.data, v(r));
    toSpectrum(gqu.data, work2.data);
    cplx* R = q(r);
    for (std::size_t c = 0; c < spec; ++c) R[c] = work2.data[c];
    toSpectrum(gqv.data, work2.data);
    for (std::size_t c = 0; c < spec; ++c) {
      R[c] = keep[c] ? -kI * (kx[c] * (U[c] + R[c]) + ky[c] * (V[c] + work2.data[c])) : cplx(0.0);
    }
  }

  void step(double dt) {
    const std::size_t m = 3 * stride;
    cplx* S = state.data;
    cplx* T = stage.data;
    cplx* K = rate.data;
    cplx* A = sum.data;
    tendency(S, K);
    for (std::size_t c = 0; c < m; ++c) {
      A[c] = K[c];
      T[c] = S[c] + 0.5 * dt * K[c];
    }
    tendency(T, K);
    for (std::size_t c = 0; c < m; ++c) {
      A[c] += 2.0 * K[c];
      T[c] = S[c] + 0.5 * dt * K[c];
    }
    tendency(T, K);
    for (std::size_t c = 0; c < m; ++c) {
      A[c] += 2.0 * K[c];
      T[c] = S[c] + dt * K[c];
    }
    tendency(T, K);
    for (std::size_t c = 0; c < m; ++c) S[c] += dt / 6.0 * (A[c] + K[c]);
    ++steps;
    if (bad) {
      throw NumericalError("reference (" + std::to_string(n) +
                               "^2 modes): the state blew up near t = " + shortestText(time) +
                               " (step " + std::to_string(steps) +
                               "): non-positive density or |u| > 100",
                           time);
    }
  }
};

Solver::Solver(const analytic::Parameters& p, const Options& o) {
  if (o.modes < 12 || o.modes > 2048)
    throw UsageError("--modes: expected 12 to 2048 grid points per direction, got " +
                     std::to_string(o.modes));
  if (!(o.courant > 0.0 && o.courant <= 8.0))
    throw UsageError("reference courant: expected a number in (0, 8], got " +
                     formatNumber(o.courant));
  if (!(p.eps > 0.0 && p.eps <= 0.25 + 1e-12))
    throw UsageError("--mach: the reference solves Mach up to 0.5, got " +
                     formatNumber(std::sqrt(p.eps)));
  if (!(p.nu >= 0.0 && std::isfinite(p.nu)))
    throw UsageError("--reynolds: expected a positive number or inf, got 1/nu = " +
                     formatNumber(1.0 / p.nu));
  impl_ = std::make_unique<Impl>(p, o);
}

Solver::~Solver() = default;

double Solver::time() const {
  return impl_->time;
}
long Solver::steps() const {
  return impl_->steps;
}
double Solver::maxTimeStep() const {
  return impl_->dtMax;
}

void Solver::advance(double t) {
  Impl& s = *impl_;
  if (!(t >= s.time - 1e-12))
    throw UsageError("reference: cannot step back from t = " + shortestText(s.time) + " to " +
                     shortestText(t));
  const double span = t - s.time;
  if (span <= 0.0) return;
  const long count = std::max(1L, static_cast<long>(std::ceil(span / s.dtMax - 1e-9)));
  const double dt = span / static_cast<double>(count);
  for (long k = 0; k < count; ++k) {
    s.step(dt);
    s.time += dt;
  }
  s.time = t;
}

Snapshot Solver::snapshot() const {
  const Impl& s = *impl_;
  Snapshot shot;
  shot.time = s.time;
  shot.eps = s.par.eps;
  shot.modes = s.n;
  shot.kmax = s.kmax;
  const int K = s.kmax;
  const std::size_t count = static_cast<std::size_t>(2 * K + 1) * (K + 1);
  shot.q.resize(count);
  shot.u.resize(count);
  shot.v.resize(count);
  for (int ky = -K; ky <= K; ++ky) {
    const int j = ky >= 0 ? ky : s.n + ky;
    for (int kx = 0; kx <= K; ++kx) {
      const std::size_t from = static_cast<std::size_t>(j) * s.half + kx;
      const std::size_t to = static_cast<std::size_t>(ky + K) * (K + 1) + kx;
      shot.q[to] = s.state.data[from];
      shot.u[to] = s.state.data[s.stride + from];
      shot.v[to] = s.state.data[2 * s.stride + from];
    }
  }
  return shot;
}

// ---------------------------------------------------------------------------------------------
// Snapshot

namespace {

// The coefficient arrays of the requested fields, in FieldArrays order, and how each maps a
// value: p = q / eps, rho = 1 + q.
struct FieldCoefficients {
  std::vector<const std::vector<cplx>*> coefficients;
  std::vector<double*> destinations;
  std::vector<double> scale, offset;
};

FieldCoefficients requested(const Snapshot& s, const analytic::FieldArrays& out,
                            std::vector<cplx>& omega) {
  FieldCoefficients f;
  auto add = [&](const std::vector<cplx>& c, double* to, double scale, double offset) {
    if (!to) return;
    f.coefficients.push_back(&c);
    f.destinations.push_back(to);
    f.scale.push_back(scale);
    f.offset.push_back(offset);
  };
  add(s.u, out.u, 1.0, 0.0);
  add(s.v, out.v, 1.0, 0.0);
  add(s.q, out.p, 1.0 / s.eps, 0.0);
  add(s.q, out.rho, 1.0, 1.0);
  if (out.omega) {
    const int K = s.kmax;
    omega.resize(s.u.size());
    for (int ky = -K; ky <= K; ++ky) {
      for (int kx = 0; kx <= K; ++kx) {
        const std::size_t c = static_cast<std::size_t>(ky + K) * (K + 1) + kx;
        omega[c] =
            kI * kTwoPi * (static_cast<double>(kx) * s.v[c] - static_cast<double>(ky) * s.u[c]);
      }
    }
    add(omega, out.omega, 1.0, 0.0);
  }
  return f;
}

}  // namespace

void Snapshot::evaluate(const double* x, const double* y, std::size_t n,
                        const analytic::FieldArrays& out, double dx, double dy) const {
  std::vector<cplx> omega;
  const FieldCoefficients f = requested(*this, out, omega);
  const int K = kmax;
  const int W = K + 1;
  // Averaging over a cell multiplies mode k by sinc(pi k width).
  std::vector<double> wx(W), wy(W);
  for (int k = 0; k <= K; ++k) {
    wx[k] = halfPlaneWeight(k) * sinc(kPi * k * dx);
    wy[k] = sinc(kPi * k * dy);
  }
  std::vector<cplx> ex(W), ey(2 * K + 1);
  for (std::size_t p = 0; p < n; ++p) {
    const cplx e1x = std::polar(1.0, kTwoPi * x[p]), e1y = std::polar(1.0, kTwoPi * y[p]);
    ex[0] = wx[0];
    cplx e = 1.0;
    for (int k = 1; k <= K; ++k) {
      e *= e1x;
      ex[k] = wx[k] * e;
    }
    ey[K] = 1.0;
    e = 1.0;
    for (int k = 1; k <= K; ++k) {
      e *= e1y;
      ey[K + k] = wy[k] * e;
      ey[K - k] = wy[k] * std::conj(e);
    }
    for (std::size_t field = 0; field < f.coefficients.size(); ++field) {
      const cplx* c = f.coefficients[field]->data();
      cplx total = 0.0;
      for (int row = 0; row < 2 * K + 1; ++row) {
        cplx line = 0.0;
        for (int k = 0; k < W; ++k) line += c[row * W + k] * ex[k];
        total += ey[row] * line;
      }
      f.destinations[field][p] = f.offset[field] + f.scale[field] * total.real();
    }
  }
}

void Snapshot::evaluateGrid(const double* xs, std::size_t nx, const double* ys, std::size_t ny,
                            double dx, double dy, const analytic::FieldArrays& out) const {
  using Matrix = Eigen::Matrix<cplx, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<cplx> omega;
  const FieldCoefficients f = requested(*this, out, omega);
  const int K = kmax;
  Matrix ex(K + 1, nx), ey(ny, 2 * K + 1);
  for (int k = 0; k <= K; ++k) {
    const double w = halfPlaneWeight(k) * sinc(kPi * k * dx);
    for (std::size_t i = 0; i < nx; ++i) ex(k, i) = w * std::polar(1.0, kTwoPi * k * xs[i]);
  }
  for (int k = -K; k <= K; ++k) {
    const double w = sinc(kPi * k * dy);
    for (std::size_t j = 0; j < ny; ++j) ey(j, k + K) = w * std::polar(1.0, kTwoPi * k * ys[j]);
  }
  for (std::size_t field = 0; field < f.coefficients.size(); ++field) {
    const Eigen::Map<const Matrix> c(f.coefficients[field]->data(), 2 * K + 1, K + 1);
    const Matrix values = ey * (c * ex);
    double* to = f.destinations[field];
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i)
        to[j * nx + i] = f.offset[field] + f.scale[field] * values(j, i).real();
  }
}

double Snapshot::kineticEnergy() const {
  // On the N x N nodes the sums integrate rho |u|^2 (degree 3 kmax < N) exactly.
  const std::size_t n = static_cast<std::size_t>(modes);
  std::vector<double> nodes(n), ux(n * n), uy(n * n), rho(n * n);
  for (std::size_t i = 0; i < n; ++i) nodes[i] = static_cast<double>(i) / modes;
  evaluateGrid(nodes.data(), n, nodes.data(), n, 0.0, 0.0,
               {ux.data(), uy.data(), nullptr, rho.data(), nullptr});
  double energy = 0, mass = 0;
  for (std::size_t c = 0; c < n * n; ++c) {
    energy += 0.5 * rho[c] * (ux[c] * ux[c] + uy[c] * uy[c]);
    mass += rho[c];
  }
  return energy / mass;
}

double Snapshot::centrePressure() const {
  const double half = 0.5;
  double p = 0;
  evaluate(&half, &half, 1, {nullptr, nullptr, &p, nullptr, nullptr});
  return p;
}

double Snapshot::maxDifference(const Snapshot& other) const {
  const int K = std::max(kmax, other.kmax);
  auto at = [](const Snapshot& s, const std::vector<cplx>& c, int ky, int kx) {
    if (std::abs(ky) > s.kmax || kx > s.kmax) return cplx(0.0);
    return c[static_cast<std::size_t>(ky + s.kmax) * (s.kmax + 1) + kx];
  };
  double du = 0, dv = 0, dp = 0;
  for (int ky = -K; ky <= K; ++ky) {
    for (int kx = 0; kx <= K; ++kx) {
      const double w = halfPlaneWeight(kx);
      du += w * std::abs(at(*this, u, ky, kx) - at(other, other.u, ky, kx));
      dv += w * std::abs(at(*this, v, ky, kx) - at(other, other.v, ky, kx));
      dp += w * std::abs(at(*this, q, ky, kx) / eps - at(other, other.q, ky, kx) / other.eps);
    }
  }
  return std::max({du, dv, dp});
}

Run solve(const analytic::Parameters& parameters, const std::vector<double>& times,
          const Options& options, bool check) {
  Run run{{}, std::numeric_limits<double>::quiet_NaN(), 0, 0};
  Solver solver(parameters, options);
  for (double t : times) {
    solver.advance(t);
    run.snapshots.push_back(solver.snapshot());
  }
  run.steps = solver.steps();
  if (!check) return run;
  Options finer = options;
  finer.modes = (3 * options.modes + 1) / 2;
  finer.courant = 0.5 * options.courant;
  Solver fine(parameters, finer);
  run.selfCheck = 0;
  run.checkModes = finer.modes;
  for (std::size_t k = 0; k < times.size(); ++k) {
    fine.advance(times[k]);
    run.selfCheck = std::max(run.selfCheck, run.snapshots[k].maxDifference(fine.snapshot()));
  }
  return run;
}

}  // namespace wctgv::reference
