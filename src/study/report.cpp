#include "study/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ostream>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/json.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "core/time.hpp"
#include "foam/case_reader.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/exact.hpp"
#include "metrics/fv_mesh.hpp"
#include "metrics/particle_vorticity.hpp"
#include "run/record.hpp"
#include "run/runner.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/output.hpp"
#include "study/spec.hpp"

namespace wctgv::study {
namespace {

struct Grid {
  int n = 0;
  std::vector<double> x, y, p, omega;  // cell centres, exact point values
};

Grid exactGrid(const Scene& scene, const analytic::Solution& exact, double t) {
  Grid g;
  g.n = scene.cells;
  const std::size_t count = static_cast<std::size_t>(g.n) * static_cast<std::size_t>(g.n);
  g.x.resize(count);
  g.y.resize(count);
  g.p.resize(count);
  g.omega.resize(count);
  for (int j = 0; j < g.n; ++j)
    for (int i = 0; i < g.n; ++i) {
      const auto k = static_cast<std::size_t>(j * g.n + i);
      g.x[k] = (i + 0.5) / g.n;
      g.y[k] = (j + 0.5) / g.n;
    }
  exact.evaluate(t, g.x.data(), g.y.data(), count,
                 {nullptr, nullptr, g.p.data(), nullptr, g.omega.data()});
  return g;
}

// The mesh solver's p and omega on the grid: exact point value + (cell value - exact cell value).
bool openfoamFields(const std::string& path, const Scene& scene, double t, const Grid& g,
                    std::vector<double>& p, std::vector<double>& omega) {
  const foam::CaseReader reader(path);
  const auto& s = scene.scales;
  const auto times = reader.times();
  const auto it = std::find_if(times.begin(), times.end(), [&](const foam::TimeDir& d) {
    return sameTime(s.fromTime(d.value), t);
  });
  if (it == times.end()) return false;
  const metrics::FvMesh fv(reader.mesh());
  const std::size_t n = fv.cells();
  if (n != g.x.size()) return false;
  const metrics::CellSamples c = metrics::cellSamples(
      scene, metrics::AnalyticExact(scene.solutionParameters()), fv,
      {reader.field(*it, "U").values, reader.field(*it, "p").values, {}}, t);
  p.assign(n, std::nan(""));
  omega.assign(n, std::nan(""));
  const auto& centres = fv.geometry().cellCentres;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = s.fromLength(centres[3 * k]), y = s.fromLength(centres[3 * k + 1]);
    const int i = std::clamp(static_cast<int>(x * g.n), 0, g.n - 1);
    const int j = std::clamp(static_cast<int>(y * g.n), 0, g.n - 1);
    const auto at = static_cast<std::size_t>(j * g.n + i);
    p[at] = g.p[at] + c.numeric.p[k] - c.exact.p[k];
    omega[at] = g.omega[at] + c.omega[k] - c.exactOmega[k];
  }
  return true;
}

// The particle solver's p and omega on the grid: exact point value + the Shepard interpolation
// of the particles' errors (the vorticity by the least-squares fit, as the metrics take it).
bool sphFields(const std::string& path, const Scene& scene, double t, const Grid& g,
               std::vector<double>& p, std::vector<double>& omega) {
  const std::string file = path + "/sph/" + sph::timeName(scene.scales.toTime(t)) + "/particles";
  if (!fs::exists(file)) return false;
  double time = 0;
  const sph::Particles q = sph::readParticles(file, scene.scales, time);
  const std::size_t n = q.size();
  const analytic::Solution exact(scene.sphSolutionParameters());
  std::vector<double> ep(n), ew(n), volume(n);
  exact.evaluate(t, q.x.data(), q.y.data(), n, {nullptr, nullptr, ep.data(), nullptr, ew.data()});
  const sph::WendlandC2 kernel(scene.sph.hOverDx / scene.cells);
  const double R2 = kernel.radius() * kernel.radius();
  sph::CellList cells(kernel.radius());
  cells.build(q.x, q.y);
  for (std::size_t i = 0; i < n; ++i) volume[i] = q.m[i] / q.rho[i];
  const auto curl = metrics::particleVorticity(q.x, q.y, q.u, q.v, scene.cellSize());
  std::vector<double> errP(n), errW(n);
  for (std::size_t i = 0; i < n; ++i) {
    errW[i] = curl[i] - ew[i];
    errP[i] = scene.scales.pressureOfDensity(q.rho[i]) - ep[i];
  }
  p.assign(g.x.size(), std::nan(""));
  omega.assign(g.x.size(), std::nan(""));
  for (std::size_t k = 0; k < g.x.size(); ++k) {
    double sw = 0, sp = 0, so = 0;
    cells.forNear(g.x[k], g.y[k], q.x, q.y, R2, [&](std::size_t j, double, double, double r2) {
      const double w = kernel.value(std::sqrt(r2)) * volume[j];
      sw += w;
      sp += w * errP[j];
      so += w * errW[j];
    });
    if (sw > 0) {
      p[k] = g.p[k] + sp / sw;
      omega[k] = g.omega[k] + so / sw;
    }
  }
  return true;
}

std::string scriptsDir() {
  if (const char* dir = std::getenv("WCTGV_SCRIPTS_DIR"); dir && *dir) return dir;
  return WCTGV_SCRIPTS_DIR;
}

}  // namespace

bool writeContourData(const std::string& studyDir, const std::string& outDir, std::ostream& out,
                      const std::string& caseName) {
  const std::string specPath = studyDir + "/study.dict";
  const Spec spec = parseSpec(readFile(specPath), specPath);
  const auto cases = expand(spec);
  // How each solver's fields reach the grid; a solver without one has no contours.
  using Sampler = bool (*)(const std::string&, const Scene&, double, const Grid&,
                           std::vector<double>&, std::vector<double>&);
  const std::vector<std::pair<std::string, Sampler>> samplers = {{"openfoam", openfoamFields},
                                                                 {"sph", sphFields}};
  auto record = [&](const Case& c, const run::Runner& r) {
    return c.runs(r.name())
               ? run::readRunRecord(r.resultsDir(studyDir + "/cases/" + c.name, c.against))
               : std::nullopt;
  };
  auto finished = [&](const Case& c, const run::Runner& r) {
    const auto rec = record(c, r);
    return rec && rec->ok;
  };
  // A case both solvers finished beats one; then the finer, then the wc initial state.
  const Case* best = nullptr;
  long bestRank = -1;
  for (const Case& c : cases) {
    if (!caseName.empty() && c.name != caseName) continue;
    int done = 0;
    for (const auto& [name, sampler] : samplers) done += finished(c, run::runner(name, "report"));
    if (done == 0) continue;
    const long rank = (done == 2 ? 1L << 30 : 0L) + 2L * c.scene.cells +
                      (c.scene.initialState == analytic::InitialState::WeaklyCompressible);
    if (rank > bestRank) {
      best = &c;
      bestRank = rank;
    }
  }
  if (!best && !caseName.empty()) {
    std::string names;
    for (const Case& c : cases) names += (names.empty() ? "" : ", ") + c.name;
    throw UsageError("--contour-case " + caseName +
                     ": expected a case of the study that a solver finished (" + names + ")");
  }
  if (!best) return false;
  const std::string path = studyDir + "/cases/" + best->name;
  const Scene& scene = best->scene;
  double t = scene.endTime;
  for (const auto& [name, sampler] : samplers)
    if (const auto r = record(*best, run::runner(name, "report")); r && r->ok)
      t = std::min(t, r->reachedTime);
  const analytic::Solution exact(scene.solutionParameters());
  const Grid g = exactGrid(scene, exact, t);

  std::vector<std::string> solvers;
  std::vector<std::vector<double>> columns;
  std::vector<double> p, w;
  for (const auto& [name, sampler] : samplers) {
    const run::Runner& r = run::runner(name, "report");
    if (finished(*best, r) && sampler(path, scene, t, g, p, w)) {
      solvers.push_back(r.solverName(scene));
      columns.push_back(p);
      columns.push_back(w);
    }
  }
  std::string csv = "x,y,p_exact,omega_exact";
  for (const auto& s : solvers) csv += ",p_" + s + ",omega_" + s;
  csv += "\n";
  auto num = [](double v) { return std::isfinite(v) ? shortestText(v) : std::string("nan"); };
  for (std::size_t k = 0; k < g.x.size(); ++k) {
    csv += num(g.x[k]) + "," + num(g.y[k]) + "," + num(g.p[k]) + "," + num(g.omega[k]);
    for (const auto& c : columns) csv += "," + num(c[k]);
    csv += "\n";
  }
  fs::create_directories(outDir + "/data");
  writeFileAtomic(outDir + "/data/contours.csv", csv);
  const json::Json meta = {
      {"case", best->name},
      {"time", json::number(t)},
      {"cells", scene.cells},
      {"file", "contours.csv"},
      {"solvers", solvers},
      {"note",
       "each solver's field is the exact point value plus its own error where it has its "
       "unknowns"}};
  writeFileAtomic(outDir + "/data/contours.json", json::dump(meta));
  out << "contours: " << best->name << " at t = " << shortestText(t) << " -> " << outDir
      << "/data/contours.csv\n";
  return true;
}

void renderReport(const std::string& studyDir, const std::string& outDir) {
  const std::string script = scriptsDir() + "/report.py";
  if (!fs::exists(script)) throw IoError(script + ": not found (set WCTGV_SCRIPTS_DIR)");
  // Debian's interpreter, where matplotlib is, before any other python3 on PATH (pyenv's here).
  const char* env = std::getenv("WCTGV_PYTHON");
  const std::string python = env && *env                      ? env
                             : fs::exists("/usr/bin/python3") ? "/usr/bin/python3"
                                                              : "python3";
  const int status = process::wait(process::spawn({python, script, studyDir, outDir}, "")).second;
  if (!process::succeeded(status))
    throw ExternalError(script + " " + process::describe(status) +
                        " (python3 with matplotlib: scripts/setup installs it)");
}

}  // namespace wctgv::study
