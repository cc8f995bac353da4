#include "metrics/exact.hpp"

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/text.hpp"
#include "core/time.hpp"

namespace wctgv::metrics {

const char* toString(Against against) {
  return against == Against::Spectral ? "spectral" : "analytic";
}

Against parseAgainst(const std::string& text, const std::string& what) {
  if (text == "analytic") return Against::Analytic;
  if (text == "spectral") return Against::Spectral;
  throw UsageError(what + ": expected analytic or spectral, got '" + text + "'");
}

double AnalyticExact::selfCheck() const {
  return std::numeric_limits<double>::quiet_NaN();
}

void AnalyticExact::evaluate(double t, const double* x, const double* y, std::size_t n, double dx,
                             double dy, const analytic::FieldArrays& out) const {
  if (dx <= 0.0 && dy <= 0.0) {
    solution_.evaluate(t, x, y, n, out);
    return;
  }
  for (std::size_t c = 0; c < n; ++c) {
    const auto r = solution_.cellAverage(x[c], y[c], dx, dy, t);
    if (out.u) out.u[c] = r.u;
    if (out.v) out.v[c] = r.v;
    if (out.p) out.p[c] = r.p;
    if (out.rho) out.rho[c] = r.rho;
    if (out.omega) out.omega[c] = r.omega;
  }
}

const reference::Snapshot& SpectralExact::at(double t) const {
  for (const auto& s : run_.snapshots)
    if (sameTime(s.time, t)) return s;
  throw InputError("spectral reference: no solution at t = " + shortestText(t) +
                   " (it was computed for the case's write times)");
}

double SpectralExact::meanPressure(const reference::Snapshot& s) {
  return s.q[static_cast<std::size_t>(s.kmax) * static_cast<std::size_t>(s.kmax + 1)].real() /
         s.eps;
}

void SpectralExact::evaluate(double t, const double* x, const double* y, std::size_t n, double dx,
                             double dy, const analytic::FieldArrays& out) const {
  at(t).evaluate(x, y, n, out, dx, dy);
}

}  // namespace wctgv::metrics
