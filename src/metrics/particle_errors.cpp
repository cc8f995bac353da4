#include "metrics/particle_errors.hpp"

#include <cmath>
#include <cstdio>

#include "metrics/particle_vorticity.hpp"
#include "sph/kernel.hpp"

namespace wctgv::metrics {

ParticleSamples particleSamples(const Scene& scene, const particles::Resolved& f,
                                bool dimensional, std::size_t& wrapped) {
  const Scales& s = scene.scales;
  const std::size_t n = f.x.size();
  ParticleSamples p;
  p.x.resize(n);
  p.y.resize(n);
  p.u.resize(n);
  p.v.resize(n);
  p.p.resize(n);
  p.rho.resize(n);
  p.volume.resize(n);
  wrapped = 0;
  const double L = dimensional ? s.length : 1.0;
  const double massScale = dimensional ? s.density * s.length * s.length : 1.0;  // per unit depth
  for (std::size_t i = 0; i < n; ++i) {
    double x = f.x[i] / L, y = f.y[i] / L;
    if (x < 0 || x >= 1 || y < 0 || y >= 1) {
      ++wrapped;
      x -= std::floor(x);
      y -= std::floor(y);
    }
    p.x[i] = x;
    p.y[i] = y;
    p.u[i] = dimensional ? s.fromVelocity(f.u[i]) : f.u[i];
    p.v[i] = dimensional ? s.fromVelocity(f.v[i]) : f.v[i];
    if (!f.rho.empty()) p.rho[i] = dimensional ? s.fromDensity(f.rho[i]) : f.rho[i];
    if (!f.p.empty()) p.p[i] = dimensional ? s.fromPressure(f.p[i]) : f.p[i];
    // The state equation of the scene supplies the one the code did not write.
    if (f.p.empty()) p.p[i] = s.pressureOfDensity(p.rho[i]);
    if (f.rho.empty()) p.rho[i] = 1.0 + s.eps() * p.p[i];
    if (!f.mass.empty())
      p.volume[i] = f.mass[i] / massScale / p.rho[i];
    else if (!f.volume.empty())
      p.volume[i] = f.volume[i] / (L * L);
    else
      p.volume[i] = 1.0 / static_cast<double>(n);
  }
  if (!f.h.empty()) {
    double sum = 0;
    for (double h : f.h) sum += h;
    p.h = sum / static_cast<double>(f.h.size()) / L;
  }
  return p;
}

TimeErrors particleErrors(const Scene& scene, const Exact& exact, const ParticleSamples& P,
                          double time, const std::string& timeName) {
  const std::size_t n = P.size();
  Samples ex{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
             std::vector<double>(n)};
  std::vector<double> eomega(n);
  exact.evaluate(time, P.x.data(), P.y.data(), n, 0.0, 0.0,
                 {ex.u.data(), ex.v.data(), ex.p.data(), ex.rho.data(), eomega.data()});
  const Samples num{P.u, P.v, P.p, P.rho};
  TimeErrors t = compare(num, ex, P.volume, exact.kineticEnergy(time));
  t.timeName = timeName;
  t.time = time;
  t.hasRho = true;
  t.omega = errorNorms(particleVorticity(P.x, P.y, P.u, P.v, scene.cellSize()), eomega, P.volume, 1);
  t.hasOmega = true;
  t.pCentreExact = exact.centrePressure(time);
  t.pCentre = particleCentrePressure(scene, exact, P, time);
  t.pCentreRelError = (t.pCentre - t.pCentreExact) / t.pCentreExact;
  return t;
}

double particleCentrePressure(const Scene& scene, const Exact& exact, const ParticleSamples& P,
                              double time) {
  // Interpolating p itself would smooth the pressure peak there by O((kh)^2) (-3.5% at 50^2,
  // already at t = 0) and read as noise; the error field has no peak.
  const sph::WendlandC2 kernel(P.h > 0 ? P.h : kCentreHOverDx / scene.cells);
  std::vector<double> x, y, w, p;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double wk = kernel.value(std::hypot(P.x[i] - 0.5, P.y[i] - 0.5));
    if (wk == 0.0) continue;  // outside the support
    x.push_back(P.x[i]);
    y.push_back(P.y[i]);
    w.push_back(wk * P.volume[i]);
    p.push_back(P.p[i]);
  }
  std::vector<double> ex(x.size());
  exact.evaluate(time, x.data(), y.data(), x.size(), 0.0, 0.0, {nullptr, nullptr, ex.data()});
  double sumW = 0, sumEW = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sumW += w[i];
    sumEW += w[i] * (p[i] - ex[i]);
  }
  return exact.centrePressure(time) + sumEW / sumW;
}

}  // namespace wctgv::metrics
