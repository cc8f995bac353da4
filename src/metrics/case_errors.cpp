#include "metrics/case_errors.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"

namespace wctgv::metrics {
namespace {

void requireFinite(const std::vector<double>& v, int components, const std::string& where,
                   const char* name) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw NumericalError(where + "/" + name + ": " + (std::isnan(v[i]) ? "NaN" : "Inf") +
                           " in cell " + std::to_string(i / static_cast<std::size_t>(components)) +
                           (components > 1 ? " component " + std::to_string(i % 3) : ""));
}

// p at (0.5, 0.5) from the 16 nearest cells: a least-squares quadratic about the point. Cell
// averages are first-order deconvolved, p_point = p_average - (h^2/24) lap p, so neither the
// interpolation nor the averaging leaves an O(h^2) bias that would read as acoustic noise.
double centreValue(const FvMesh& fv, const std::vector<double>& p, double length, double h) {
  const auto& g = fv.geometry().cellCentres;
  const auto cells = fv.nearestCells(0.5 * length, 0.5 * length, 16);
  Eigen::MatrixXd A(static_cast<Eigen::Index>(cells.size()), 6);
  Eigen::VectorXd b(static_cast<Eigen::Index>(cells.size()));
  for (std::size_t r = 0; r < cells.size(); ++r) {
    const auto i = static_cast<Eigen::Index>(r);
    const double dx = g[3 * cells[r]] / length - 0.5, dy = g[3 * cells[r] + 1] / length - 0.5;
    A.row(i) << 1.0, dx, dy, dx * dx, dx * dy, dy * dy;
    b(i) = p[cells[r]];
  }
  const Eigen::VectorXd q = A.colPivHouseholderQr().solve(b);
  return q(0) - h * h / 24.0 * (2.0 * q(3) + 2.0 * q(5));
}

}  // namespace

TimeErrors timeErrors(const Scene& scene, const FvMesh& fv, const FieldSet& f, double time,
                      const std::string& timeName, const std::string& where) {
  const auto& s = scene.scales;
  const std::size_t n = fv.cells();
  requireFinite(f.U, 3, where, "U");
  requireFinite(f.p, 1, where, "p");
  requireFinite(f.rho, 1, where, "rho");

  // Dimensionless numeric fields.
  std::vector<double> U(2 * n), p(n), rho(n);
  for (std::size_t c = 0; c < n; ++c) {
    U[2 * c] = s.fromVelocity(f.U[3 * c]);
    U[2 * c + 1] = s.fromVelocity(f.U[3 * c + 1]);
    p[c] = s.fromPressure(f.p[c]);
    rho[c] = f.rho.empty() ? 1.0 + s.eps() * p[c] : s.fromDensity(f.rho[c]);
  }

  // Exact values at the cell centres, averaged over the cells when the case was initialised so
  // and the mesh is the scene's N x N lattice.
  const analytic::Solution exact(scene.solutionParameters());
  const auto& g = fv.geometry();
  std::vector<double> x(n), y(n), volumes(n);
  for (std::size_t c = 0; c < n; ++c) {
    x[c] = s.fromLength(g.cellCentres[3 * c]);
    y[c] = s.fromLength(g.cellCentres[3 * c + 1]);
    volumes[c] = g.cellVolumes[c];
  }
  const bool average =
      scene.cellValue == CellValue::Average &&
      n == static_cast<std::size_t>(scene.cells) * static_cast<std::size_t>(scene.cells);
  std::vector<double> eu(n), ev(n), ep(n), erho(n), eomega(n);
  if (average) {
    for (std::size_t c = 0; c < n; ++c) {
      const auto r = exact.cellAverage(x[c], y[c], scene.cellSize(), scene.cellSize(), time);
      eu[c] = r.u;
      ev[c] = r.v;
      ep[c] = r.p;
      erho[c] = r.rho;
      eomega[c] = r.omega;
    }
  } else {
    exact.evaluate(time, x.data(), y.data(), n,
                   {eu.data(), ev.data(), ep.data(), erho.data(), eomega.data()});
  }
  std::vector<double> exactU(2 * n);
  for (std::size_t c = 0; c < n; ++c) {
    exactU[2 * c] = eu[c];
    exactU[2 * c + 1] = ev[c];
  }

  TimeErrors t;
  t.timeName = timeName;
  t.time = time;
  t.hasRho = !f.rho.empty();
  t.U = errorNorms(U, exactU, volumes, 2);
  t.p = errorNorms(p, ep, volumes, 1);
  // The mean of p follows the total mass (rho = 1 + eps p), so it is reported apart: the
  // mean-free norm measures the pressure's shape alone.
  double pMean = 0, eMean = 0, mass = 0, ke = 0;
  for (std::size_t c = 0; c < n; ++c) {
    pMean += p[c] * volumes[c];
    eMean += ep[c] * volumes[c];
    mass += rho[c] * volumes[c];
    ke += 0.5 * rho[c] * (U[2 * c] * U[2 * c] + U[2 * c + 1] * U[2 * c + 1]) * volumes[c];
  }
  pMean /= fv.totalVolume();
  eMean /= fv.totalVolume();
  std::vector<double> pFree(n), eFree(n);
  for (std::size_t c = 0; c < n; ++c) {
    pFree[c] = p[c] - pMean;
    eFree[c] = ep[c] - eMean;
  }
  t.pMeanFree = errorNorms(pFree, eFree, volumes, 1);
  if (t.hasRho) t.rho = errorNorms(rho, erho, volumes, 1);

  // Vorticity from the solver's own Gauss gradient of the velocity, in 1/m: scaled by L.
  std::vector<double> omega = fv.vorticity(U);
  for (double& w : omega) w *= s.length;
  t.omega = errorNorms(omega, eomega, volumes, 1);

  t.ke = ke / mass;
  t.keExact = exact.kineticEnergy(time);
  t.keRelError = (t.ke - t.keExact) / t.keExact;
  t.massDrift = mass / fv.totalVolume() - 1.0;

  t.pCentre = centreValue(fv, p, s.length, average ? scene.cellSize() : 0.0);
  t.pCentreExact = exact.centrePressure(time);
  t.pCentreRelError = (t.pCentre - t.pCentreExact) / t.pCentreExact;
  return t;
}

double acousticNoise(const Scene& scene, const std::vector<TimeErrors>& times) {
  if (times.empty()) return NAN;
  const analytic::Solution exact(scene.solutionParameters());
  double sum = 0;
  for (const auto& t : times) {
    const double F = exact.decay(t.time);
    const double e = (t.pCentre - t.pCentreExact) / (0.5 * F * F);
    sum += e * e;
  }
  return std::sqrt(sum / static_cast<double>(times.size()));
}

}  // namespace wctgv::metrics
