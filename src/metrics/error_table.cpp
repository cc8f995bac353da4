#include "metrics/error_table.hpp"

#include <cmath>
#include <filesystem>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/json.hpp"
#include "foam/format.hpp"

namespace wctgv::metrics {
namespace {

void addNorms(std::vector<std::string>& c, const std::string& field) {
  for (const char* n : {"L1", "L2", "Linf", "L1rel", "L2rel", "Linfrel"})
    c.push_back(field + "_" + n);
}
void addNorms(std::vector<double>& v, const Norms& n, bool present = true) {
  for (double x : {n.l1, n.l2, n.linf, n.l1Rel, n.l2Rel, n.linfRel}) v.push_back(present ? x : NAN);
}
std::string num(double v) {
  return std::isfinite(v) ? foam::number(v) : std::string("nan");
}
using json::quote;
std::string jsonNum(double v) {
  return json::number(v);
}

}  // namespace

std::vector<std::string> errorColumns() {
  std::vector<std::string> c = {"time"};
  for (const char* f : {"U", "p", "pMeanFree", "rho", "omega"}) addNorms(c, f);
  for (const char* k : {"ke", "ke_exact", "ke_relerr", "pCentre", "pCentre_exact", "pCentre_relerr",
                        "mass_drift", "speed_max", "speed_max_exact", "speed_L1rel_mean",
                        "pMeanFree_L1rel_max", "pCentre_meanfree_relerr"})
    c.push_back(k);
  return c;
}

std::vector<double> errorRow(const TimeErrors& t) {
  std::vector<double> v = {t.time};
  addNorms(v, t.U);
  addNorms(v, t.p);
  addNorms(v, t.pMeanFree);
  addNorms(v, t.rho, t.hasRho);
  addNorms(v, t.omega, t.hasOmega);
  for (double x :
       {t.ke, t.keExact, t.keRelError, t.pCentre, t.pCentreExact, t.pCentreRelError, t.massDrift,
        t.maxSpeed, t.maxSpeedExact, t.speedL1RelMean, t.pL1RelMax, t.pCentreMeanFreeRelError()})
    v.push_back(x);
  return v;
}

std::string errorsCsv(const std::vector<TimeErrors>& times) {
  std::string s;
  const auto cols = errorColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) s += (i ? "," : "") + cols[i];
  s += '\n';
  for (const auto& t : times) {
    const auto row = errorRow(t);
    for (std::size_t i = 0; i < row.size(); ++i) s += (i ? "," : "") + num(row[i]);
    s += '\n';
  }
  return s;
}

std::string summaryJson(const std::string& casePath, const std::string& solver, const Scene& scene,
                        const std::vector<TimeErrors>& times, double noise) {
  const auto& sc = scene.scales;
  std::string s = "{\n";
  s += "  \"case\": " + quote(casePath) + ",\n";
  s += "  \"solver\": " + quote(solver) + ",\n";
  s += "  \"scene\": {\"mach\": " + jsonNum(sc.mach) +
       ", \"reynolds\": " + (sc.isInviscid() ? std::string("null") : jsonNum(sc.reynolds)) +
       ", \"cells\": " + std::to_string(scene.cells) +
       ", \"viscousForm\": " + quote(analytic::toString(scene.viscousForm)) +
       ", \"initialState\": " + quote(analytic::toString(scene.initialState)) +
       ", \"cellValue\": " + quote(toString(scene.cellValue)) + "},\n";
  s += "  \"times\": " + std::to_string(times.size()) + ",\n";
  s += "  \"acousticNoise\": " + jsonNum(noise) + ",\n";
  s += "  \"acousticNoiseMeanFree\": " + jsonNum(acousticNoise(scene, times, true)) + ",\n";
  const auto cols = errorColumns();
  auto object = [&](const std::vector<double>& row) {
    std::string o = "{";
    for (std::size_t i = 0; i < cols.size(); ++i)
      o += (i ? ", " : "") + quote(cols[i]) + ": " + jsonNum(row[i]);
    return o + "}";
  };
  if (!times.empty()) {
    s += "  \"latest\": " + object(errorRow(times.back())) + ",\n";
    std::vector<double> worst(cols.size(), 0.0);
    for (const auto& t : times) {
      const auto row = errorRow(t);
      for (std::size_t i = 0; i < row.size(); ++i)
        if (std::isfinite(row[i])) worst[i] = std::max(worst[i], std::abs(row[i]));
    }
    s += "  \"maxAbsOverTime\": " + object(worst) + ",\n";
  }
  s += "  \"note\": " +
       quote(sc.isInviscid() ? "inviscid: the analytic solution is exact to O(Ma^4)"
                             : "viscous: the analytic solution carries an O(Ma^2/Re) model error") +
       "\n}\n";
  return s;
}

void writeErrorFiles(const std::string& casePath, const std::string& name,
                     const std::string& solver, const Scene& scene,
                     const std::vector<TimeErrors>& times) {
  const std::string dir = casePath + "/postProcessing/" + name;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create: " + ec.message());
  writeFileAtomic(dir + "/errors.csv", errorsCsv(times));
  writeFileAtomic(dir + "/summary.json",
                  summaryJson(casePath, solver, scene, times, acousticNoise(scene, times)));
}

}  // namespace wctgv::metrics
