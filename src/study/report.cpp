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
#include "foam/scene_dict.hpp"
#include "run/record.hpp"
#include "run/runner.hpp"
#include "study/spec.hpp"

namespace wctgv::study {
namespace {

run::ContourGrid exactGrid(const Scene& scene, const analytic::Solution& exact, double t) {
  run::ContourGrid g;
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
  auto record = [&](const Case& c, const run::Runner& r) {
    return c.runs(r.name())
               ? run::readRunRecord(r.resultsDir(studyDir + "/cases/" + c.name, c.against))
               : std::nullopt;
  };
  auto finished = [&](const Case& c, const run::Runner& r) {
    const auto rec = record(c, r);
    return rec && rec->ok;
  };
  // A case more solvers finished beats one with fewer; then the finer, then the wc initial state.
  const Case* best = nullptr;
  long bestRank = -1;
  for (const Case& c : cases) {
    if (!caseName.empty() && c.name != caseName) continue;
    long done = 0;
    for (const run::Runner* r : run::runners()) done += finished(c, *r);
    if (done == 0) continue;
    const long rank = (done << 30) + 2L * c.scene.cells +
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
  for (const run::Runner* runner : run::runners())
    if (const auto r = record(*best, *runner); r && r->ok) t = std::min(t, r->reachedTime);
  const analytic::Solution exact(scene.solutionParameters());
  const run::ContourGrid g = exactGrid(scene, exact, t);

  std::vector<std::string> solvers;
  std::vector<std::vector<double>> columns;
  std::vector<double> p, w;
  for (const run::Runner* runner : run::runners()) {
    const run::Runner& r = *runner;
    if (finished(*best, r) && r.contourFields(path, scene, t, g, p, w)) {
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
