#include "metrics/case_errors.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "foam/centre_probes.hpp"

namespace wctgv::metrics {
namespace {

void requireFinite(const std::vector<double>& v, int components, const std::string& where,
                   const char* name, double time) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw NumericalError(where + "/" + name + ": " + (std::isnan(v[i]) ? "NaN" : "Inf") +
                               " in cell " +
                               std::to_string(i / static_cast<std::size_t>(components)) +
                               (components > 1 ? " component " + std::to_string(i % 3) : ""),
                           time);
}

}  // namespace

CentreStencil centreStencil(const Scene& scene, const FvMesh& fv) {
  CentreStencil st;
  const auto& g = fv.geometry().cellCentres;
  const double length = scene.scales.length;
  st.cells = foam::centreCells(fv.geometry(), length);
  for (std::size_t c : st.cells) {
    st.x.push_back(g[3 * c] / length);
    st.y.push_back(g[3 * c + 1] / length);
  }
  st.averages =
      scene.cellValue == CellValue::Average &&
      fv.cells() == static_cast<std::size_t>(scene.cells) * static_cast<std::size_t>(scene.cells);
  return st;
}

double centreValue(const Scene& scene, const CentreStencil& st, const std::vector<double>& p) {
  const auto n = static_cast<Eigen::Index>(st.cells.size());
  Eigen::MatrixXd A(n, 6);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto r = static_cast<std::size_t>(i);
    const double dx = st.x[r] - 0.5, dy = st.y[r] - 0.5;
    A.row(i) << 1.0, dx, dy, dx * dx, dx * dy, dy * dy;
    b(i) = p[r];
  }
  const Eigen::VectorXd q = A.colPivHouseholderQr().solve(b);
  const double h = st.averages ? scene.cellSize() : 0.0;
  return q(0) - h * h / 24.0 * (2.0 * q(3) + 2.0 * q(5));
}

double centreExact(const Scene& scene, const CentreStencil& st, const Exact& exact, double t) {
  const double width = st.averages ? scene.cellSize() : 0.0;
  std::vector<double> p(st.cells.size());
  exact.evaluate(t, st.x.data(), st.y.data(), p.size(), width, width, {nullptr, nullptr, p.data()});
  return centreValue(scene, st, p);
}

TimeErrors compare(const Samples& num, const Samples& ex, const std::vector<double>& volumes,
                   double keExact) {
  const std::size_t n = volumes.size();
  std::vector<double> U(2 * n), exactU(2 * n);
  double total = 0, pMean = 0, eMean = 0, mass = 0, ke = 0, maxSpeed = 0, maxSpeedExact = 0;
  double speedL1 = 0, speedMean = 0, pMaxExact = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const double w = volumes[c];
    U[2 * c] = num.u[c];
    U[2 * c + 1] = num.v[c];
    exactU[2 * c] = ex.u[c];
    exactU[2 * c + 1] = ex.v[c];
    total += w;
    pMean += num.p[c] * w;
    eMean += ex.p[c] * w;
    mass += num.rho[c] * w;
    ke += 0.5 * num.rho[c] * (num.u[c] * num.u[c] + num.v[c] * num.v[c]) * w;
    const double speed = std::hypot(num.u[c], num.v[c]), exactSpeed = std::hypot(ex.u[c], ex.v[c]);
    maxSpeed = std::max(maxSpeed, speed);
    maxSpeedExact = std::max(maxSpeedExact, exactSpeed);
    speedL1 += std::abs(speed - exactSpeed) * w;
    speedMean += exactSpeed * w;
    pMaxExact = std::max(pMaxExact, std::abs(ex.p[c]));
  }
  pMean /= total;
  eMean /= total;
  TimeErrors t;
  t.pMean = pMean;
  t.pMeanExact = eMean;
  t.U = errorNorms(U, exactU, volumes, 2);
  t.p = errorNorms(num.p, ex.p, volumes, 1);
  // The mean of p follows the total mass (rho = 1 + eps p), so it is reported apart: the
  // mean-free norm measures the pressure's shape alone.
  std::vector<double> pFree(n), eFree(n);
  for (std::size_t c = 0; c < n; ++c) {
    pFree[c] = num.p[c] - pMean;
    eFree[c] = ex.p[c] - eMean;
  }
  t.pMeanFree = errorNorms(pFree, eFree, volumes, 1);
  t.rho = errorNorms(num.rho, ex.rho, volumes, 1);
  t.ke = ke / mass;
  t.keExact = keExact;
  t.keRelError = (t.ke - keExact) / keExact;
  t.massDrift = mass / total - 1.0;
  t.maxSpeed = maxSpeed;
  t.maxSpeedExact = maxSpeedExact;
  t.speedL1RelMean = speedL1 / speedMean;
  t.pL1RelMax = t.pMeanFree.l1 / pMaxExact;
  return t;
}

CellSamples cellSamples(const Scene& scene, const Exact& exact, const FvMesh& fv, const FieldSet& f,
                        double time) {
  const auto& s = scene.scales;
  const std::size_t n = fv.cells();
  CellSamples r;
  r.numeric = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
               std::vector<double>(n)};
  Samples& num = r.numeric;
  for (std::size_t c = 0; c < n; ++c) {
    num.u[c] = s.fromVelocity(f.U[3 * c]);
    num.v[c] = s.fromVelocity(f.U[3 * c + 1]);
    num.p[c] = s.fromPressure(f.p[c]);
    num.rho[c] = f.rho.empty() ? 1.0 + s.eps() * num.p[c] : s.fromDensity(f.rho[c]);
  }

  const auto& g = fv.geometry();
  std::vector<double> x(n), y(n);
  for (std::size_t c = 0; c < n; ++c) {
    x[c] = s.fromLength(g.cellCentres[3 * c]);
    y[c] = s.fromLength(g.cellCentres[3 * c + 1]);
  }
  r.averages = scene.cellValue == CellValue::Average &&
               n == static_cast<std::size_t>(scene.cells) * static_cast<std::size_t>(scene.cells);
  const double width = r.averages ? scene.cellSize() : 0.0;
  r.exact = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
             std::vector<double>(n)};
  r.exactOmega.resize(n);
  exact.evaluate(time, x.data(), y.data(), n, width, width,
                 {r.exact.u.data(), r.exact.v.data(), r.exact.p.data(), r.exact.rho.data(),
                  r.exactOmega.data()});

  // Vorticity from the solver's own Gauss gradient of the velocity, in 1/m: scaled by L.
  std::vector<double> uv(2 * n);
  for (std::size_t c = 0; c < n; ++c) {
    uv[2 * c] = num.u[c];
    uv[2 * c + 1] = num.v[c];
  }
  r.omega = fv.vorticity(uv);
  for (double& w : r.omega) w *= s.length;
  return r;
}

TimeErrors timeErrors(const Scene& scene, const Exact& exact, const FvMesh& fv, const FieldSet& f,
                      double time, const std::string& timeName, const std::string& where) {
  requireFinite(f.U, 3, where, "U", time);
  requireFinite(f.p, 1, where, "p", time);
  requireFinite(f.rho, 1, where, "rho", time);
  const CellSamples c = cellSamples(scene, exact, fv, f, time);
  const std::vector<double>& volumes = fv.geometry().cellVolumes;

  TimeErrors t = compare(c.numeric, c.exact, volumes, exact.kineticEnergy(time));
  t.timeName = timeName;
  t.time = time;
  t.hasRho = !f.rho.empty();
  t.omega = errorNorms(c.omega, c.exactOmega, volumes, 1);
  t.hasOmega = true;

  const CentreStencil stencil = centreStencil(scene, fv);
  std::vector<double> atStencil;
  for (std::size_t cell : stencil.cells) atStencil.push_back(c.numeric.p[cell]);
  t.pCentre = centreValue(scene, stencil, atStencil);
  t.pCentreExact = exact.centrePressure(time);
  t.pCentreRelError = (t.pCentre - t.pCentreExact) / t.pCentreExact;
  return t;
}

double acousticNoise(const Scene& scene, const std::vector<TimeErrors>& times, bool meanFree) {
  if (times.empty()) return NAN;
  const analytic::Solution exact(scene.solutionParameters());
  double sum = 0;
  for (const auto& t : times) {
    const double F = exact.decay(t.time);
    const double e =
        (meanFree ? t.pCentreMeanFreeRelError() * t.pCentreExact : t.pCentre - t.pCentreExact) /
        (0.5 * F * F);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(times.size()));
}

}  // namespace wctgv::metrics
