#include "analytic/wctgv_solution.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace wctgv::analytic {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kK = 2.0 * kPi;

double sinc(double z) {
  return std::abs(z) < 1e-8 ? 1.0 - z * z / 6.0 : std::sin(z) / z;
}

// c_V of P3 for each viscous form.
double pressureCoefficient(ViscousForm form) {
  switch (form) {
    case ViscousForm::D:
      return kPi / 10.0;
    case ViscousForm::N:
      return -kPi / 15.0;
    case ViscousForm::K:
      return kPi / 5.0;
  }
  return 0.0;
}

// The spatial shapes the solution combines, shared by the fields and their terms.
inline double p4Shape(const Harmonics& hx, const Harmonics& hy) {
  return (31.0 / 6080.0) * (hx.c2 + hy.c2 - hx.c4 - hy.c4) + (159.0 / 1520.0) * hx.c2 * hy.c2 -
         (1.0 / 190.0) * (hx.c2 * hy.c4 + hx.c4 * hy.c2);
}
inline double p3Shape(const Harmonics& hx, const Harmonics& hy) {
  return hx.c3 * hy.c1 - hx.c1 * hy.c3;
}
inline double w3Shape(const Harmonics& hx, const Harmonics& hy) {
  return 54.0 * hx.s3 * hy.s3 + 10.0 * (hx.s1 * hy.s3 + hx.s3 * hy.s1);
}

}  // namespace

const char* toString(ViscousForm form) {
  switch (form) {
    case ViscousForm::D:
      return "D";
    case ViscousForm::N:
      return "N";
    case ViscousForm::K:
      return "K";
  }
  return "?";
}

const char* toString(InitialState state) {
  return state == InitialState::Classic ? "classic" : "wc";
}

ViscousForm parseViscousForm(const char* text, const char* what) {
  const std::string s(text);
  if (s == "D") return ViscousForm::D;
  if (s == "N") return ViscousForm::N;
  if (s == "K") return ViscousForm::K;
  throw UsageError(std::string(what) + ": expected viscous form D, N or K, got '" + s + "'");
}

InitialState parseInitialState(const char* text, const char* what) {
  const std::string s(text);
  if (s == "wc") return InitialState::WeaklyCompressible;
  if (s == "classic") return InitialState::Classic;
  throw UsageError(std::string(what) + ": expected initial state wc or classic, got '" + s + "'");
}

Harmonics Harmonics::at(double x, double width) {
  const double X = kK * x;
  const double s = std::sin(X), c = std::cos(X);
  Harmonics h;
  h.s1 = s;
  h.c1 = c;
  h.s2 = 2.0 * s * c;
  h.c2 = 2.0 * c * c - 1.0;
  h.s3 = s * (3.0 - 4.0 * s * s);
  h.c3 = c * (4.0 * c * c - 3.0);
  h.c4 = 2.0 * h.c2 * h.c2 - 1.0;
  if (width > 0.0) {
    const double half = 0.5 * kK * width;
    const double f1 = sinc(half), f2 = sinc(2.0 * half), f3 = sinc(3.0 * half);
    h.s1 *= f1;
    h.c1 *= f1;
    h.s2 *= f2;
    h.c2 *= f2;
    h.s3 *= f3;
    h.c3 *= f3;
    h.c4 *= sinc(4.0 * half);
  }
  return h;
}

Solution::Solution(const Parameters& parameters) : params_(parameters) {
  if (!(params_.eps > 0.0 && params_.eps < 1.0))
    throw UsageError("eps = Ma^2: expected a value in (0, 1), got " + std::to_string(params_.eps));
  if (!(params_.nu >= 0.0 && std::isfinite(params_.nu)))
    throw UsageError("nu = 1/Re: expected a finite value >= 0, got " + std::to_string(params_.nu));
}

double Solution::decay(double t) const {
  return std::exp(-8.0 * kPi * kPi * params_.nu * t);
}

Solution::Weights Solution::weights(double t) const {
  const double F = decay(t), F2 = F * F, F3 = F2 * F, F4 = F2 * F2;
  const double eps = params_.eps, nu = params_.nu;
  Weights w{};
  w.eps = eps;
  w.u0 = F;
  w.pc2 = 0.25 * F2;
  w.w0 = 2.0 * kK * F;
  if (params_.state == InitialState::WeaklyCompressible) {
    w.u2 = eps * F2 * nu * kK / 2.0;
    w.u3 = eps * F3 / 3040.0;
    if (params_.form == ViscousForm::N) w.pc2 += eps * F2 * 4.0 * kPi * kPi * nu * nu / 3.0;
    w.p3 = eps * F3 * nu * pressureCoefficient(params_.form);
    w.p4 = eps * F4;
    w.w3 = eps * F3 * 7.0 * kK / 3040.0;
  }
  return w;
}

PointValues Solution::combine(const Weights& w, const Harmonics& hx, const Harmonics& hy) {
  const double P4 = p4Shape(hx, hy);
  PointValues r;
  r.u = w.u0 * hx.s1 * hy.c1 + w.u2 * hx.s2 +
        w.u3 * (97.0 * hx.s1 * hy.c3 - 221.0 * hx.s3 * hy.c1 + 63.0 * hx.s3 * hy.c3);
  r.v = -w.u0 * hx.c1 * hy.s1 + w.u2 * hy.s2 +
        w.u3 * (221.0 * hx.c1 * hy.s3 - 97.0 * hx.c3 * hy.s1 - 63.0 * hx.c3 * hy.s3);
  r.p = w.pc2 * (hx.c2 + hy.c2) + w.p3 * p3Shape(hx, hy) + w.p4 * P4;
  r.rho = 1.0 + w.eps * r.p;
  r.omega = w.w0 * hx.s1 * hy.s1 + w.w3 * w3Shape(hx, hy);
  return r;
}

Terms Solution::terms(double x, double y) const {
  const Harmonics hx = Harmonics::at(x), hy = Harmonics::at(y);
  const double nu = params_.nu;
  Terms t;
  t.P0 = 0.25 * (hx.c2 + hy.c2);
  t.P2 = params_.form == ViscousForm::N ? 4.0 * kPi * kPi * nu * nu / 3.0 * (hx.c2 + hy.c2) : 0.0;
  t.P3 = nu * pressureCoefficient(params_.form) * p3Shape(hx, hy);
  t.P4 = p4Shape(hx, hy);
  t.W0 = 2.0 * kK * hx.s1 * hy.s1;
  t.W3 = 7.0 * kK / 3040.0 * w3Shape(hx, hy);
  return t;
}

PointValues Solution::at(double x, double y, double t) const {
  return combine(weights(t), Harmonics::at(x), Harmonics::at(y));
}

PointValues Solution::cellAverage(double x, double y, double dx, double dy, double t) const {
  return combine(weights(t), Harmonics::at(x, dx), Harmonics::at(y, dy));
}

namespace {
inline void store(const FieldArrays& out, std::size_t k, const PointValues& r) {
  if (out.u) out.u[k] = r.u;
  if (out.v) out.v[k] = r.v;
  if (out.p) out.p[k] = r.p;
  if (out.rho) out.rho[k] = r.rho;
  if (out.omega) out.omega[k] = r.omega;
}
}  // namespace

void Solution::evaluate(double t, const double* x, const double* y, std::size_t n,
                        const FieldArrays& out) const {
  const Weights w = weights(t);
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long k = 0; k < count; ++k) {
    store(out, static_cast<std::size_t>(k), combine(w, Harmonics::at(x[k]), Harmonics::at(y[k])));
  }
}

void Solution::evaluateGrid(double t, const double* xs, std::size_t nx, const double* ys,
                            std::size_t ny, double dx, double dy, const FieldArrays& out) const {
  const Weights w = weights(t);
  std::vector<Harmonics> hx(nx), hy(ny);
  for (std::size_t i = 0; i < nx; ++i) hx[i] = Harmonics::at(xs[i], dx);
  for (std::size_t j = 0; j < ny; ++j) hy[j] = Harmonics::at(ys[j], dy);
  const auto rows = static_cast<long>(ny);
#pragma omp parallel for schedule(static)
  for (long j = 0; j < rows; ++j) {
    const std::size_t base = static_cast<std::size_t>(j) * nx;
    for (std::size_t i = 0; i < nx; ++i) store(out, base + i, combine(w, hx[i], hy[j]));
  }
}

double Solution::kineticEnergy(double t) const {
  const double F = decay(t);
  return 0.25 * F * F;
}

double Solution::centrePressure(double t) const {
  const double F = decay(t), F2 = F * F;
  if (params_.state == InitialState::Classic) return 0.5 * F2;
  // At X = Y = pi: c2 = c4 = 1 and c3X cY - cX c3Y = 0, so P3 vanishes and P4 = 143/1520.
  const double nu = params_.nu;
  const double p2 = params_.form == ViscousForm::N ? 8.0 * kPi * kPi * nu * nu / 3.0 : 0.0;
  return 0.5 * F2 + params_.eps * (F2 * p2 + F2 * F2 * 143.0 / 1520.0);
}

}  // namespace wctgv::analytic
