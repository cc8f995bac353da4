// OpenFOAM as a runner: the scene's solver (sonicLiquidFoam or rhoPimpleFoam) run on the case as a
// child process, optionally on MPI ranks, then every written time read back and measured.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <ostream>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "core/time.hpp"
#include "foam/case_check.hpp"
#include "foam/case_reader.hpp"
#include "foam/centre_probes.hpp"
#include "foam/format.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/error_table.hpp"
#include "metrics/exact.hpp"
#include "metrics/fv_mesh.hpp"
#include "run/reference.hpp"
#include "run/runner.hpp"
#include "run/stopwatch.hpp"

namespace wctgv::run {
namespace {

void writeDecomposeParDict(const std::string& casePath, int processes) {
  // The mesh is one cell deep: split along x only.
  const std::string text = foam::header("dictionary", "system", "decomposeParDict", "ascii", "") +
                           "numberOfSubdomains " + std::to_string(processes) +
                           ";\nmethod simple;\nsimpleCoeffs\n{\n    n (" +
                           std::to_string(processes) + " 1 1);\n    delta 0.001;\n}\n";
  writeFileAtomic(casePath + "/system/decomposeParDict", text);
}

// The mesh solver's p and omega on the grid: exact point value + (cell value - exact cell value).
bool openfoamFields(const std::string& path, const Scene& scene, double t, const ContourGrid& g,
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
  const metrics::CellSamples c =
      metrics::cellSamples(scene, metrics::AnalyticExact(scene.solutionParameters()), fv,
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

// The centre pressure at every step from the case's function objects (foam/centre_probes.hpp),
// t = 0 from 0/; none, with a warning that the noise is the written times', for a case without
// their output.
std::optional<metrics::CentreHistory> centreHistory(const std::string& path,
                                                    const foam::CaseReader& reader,
                                                    const metrics::FvMesh& fv, const Scene& scene,
                                                    const metrics::Exact& exact,
                                                    std::ostream& out) {
  const auto files = foam::readCentreFiles(path);
  const auto written = reader.times();
  const auto zero = std::find_if(written.begin(), written.end(),
                                 [](const foam::TimeDir& t) { return t.value == 0.0; });
  if (!files || zero == written.end()) {
    const bool listed =
        readFile(path + "/system/controlDict").find(foam::kCentreProbes) != std::string::npos;
    out << "wctgv: warning: "
        << (listed ? path + "/postProcessing/" + foam::kCentreProbes +
                         ": no output of the centre-pressure function objects from t = 0"
                   : path +
                         "/system/controlDict: no centre-pressure function objects (a case "
                         "written before wctgv init added them)")
        << ": the acoustic noise is from the written times alone\n";
    return std::nullopt;
  }
  std::vector<double> p = reader.field(*zero, "p").values;
  for (double& v : p) v = scene.scales.fromPressure(v);
  const metrics::CentreStencil stencil = metrics::centreStencil(scene, fv);
  metrics::CentreHistory h = metrics::probeHistory(
      scene, exact, stencil, *files, metrics::meshRow(scene, exact, stencil, fv, p, 0.0));
  // A run restarted from a later time writes its function objects' files under that time: the
  // history from 0 would stop short of the run.
  double latest = 0;
  for (const auto& t : written) latest = std::max(latest, scene.scales.fromTime(t.value));
  if (h.back().time < latest && !sameTime(h.back().time, latest)) {
    out << "wctgv: warning: " << files->probesPath
        << ": ends at t = " << shortestText(h.back().time) << ", before the latest written time "
        << shortestText(latest)
        << " (a run restarted later?): the acoustic noise is from the written times alone\n";
    return std::nullopt;
  }
  return h;
}

class OpenfoamRunner : public Runner {
 public:
  std::string name() const override { return "openfoam"; }
  std::string solverName(const Scene& scene) const override { return toString(scene.solver); }
  std::string resultsName() const override { return "wctgv"; }
  // The top-level keys alone: the blocks (sph, external) are other solvers'.
  bool reads(const std::string& key) const override { return findField(sceneFields(), key); }
  std::vector<Setting> settings() const override {
    return {{"processes",
             Setting::Kind::Count,
             "1",
             "MPI ranks of an OpenFOAM run (decomposePar, mpirun -np)",
             {}}};
  }
  int slots(const RunOptions& o) const override { return processes(o); }
  // The solver's own log says its time.
  double reachedTime(const std::string& casePath, const std::string&) const override {
    const Scene scene = foam::readScene(casePath);
    const auto t = foam::lastLoggedTime(casePath + "/log." + solverName(scene));
    return t ? scene.scales.fromTime(*t) : -1;
  }

  // Written times but 0, processor directories, the results.
  void clear(const std::string& casePath) const override {
    for (const auto& t : foam::listTimes(casePath))
      if (t.value != 0.0) fs::remove_all(casePath + "/" + t.name);
    for (const auto& e : fs::directory_iterator(casePath))
      if (e.path().filename().string().rfind("processor", 0) == 0) fs::remove_all(e.path());
    foam::removeCentreFiles(casePath);
    clearResults(casePath);
  }

  RunResult run(const std::string& casePath, const RunOptions& o, Observer& /*observer*/,
                std::ostream& log) const override {
    const Scene scene = foam::readScene(casePath);
    // Debian's OpenFOAM binaries find their etc/ through it.
    setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
    const std::string solver = toString(scene.solver);
    std::vector<std::string> argv = {solver};
    const int ranks = processes(o);
    if (ranks > 1) {
      writeDecomposeParDict(casePath, ranks);
      const int status =
          process::run({"decomposePar", "-force"}, casePath + "/log.decomposePar", casePath);
      if (process::interrupted(status)) throw Interrupted(casePath + ": decomposePar interrupted");
      if (!process::succeeded(status))
        throw ExternalError(casePath + ": decomposePar " + process::describe(status) +
                            " (log: " + casePath + "/log.decomposePar)");
      argv = {"mpirun", "-np", std::to_string(ranks), "-x", "WM_PROJECT_DIR"};
      if (geteuid() == 0) argv.insert(argv.begin() + 1, "--allow-run-as-root");
      argv.insert(argv.begin() + 1, "--oversubscribe");
      argv.push_back(solver);
      argv.push_back("-parallel");
    }
    const std::string logPath = casePath + "/log." + solver;
    log << "run-case: " << solver << (ranks > 1 ? " on " + std::to_string(ranks) + " ranks" : "")
        << ", log " << logPath << std::endl;
    RunResult result{scene, {}, {}};
    RunRecord& r = result.record;
    const Stopwatch clock(RUSAGE_CHILDREN);
    const int status = process::run(argv, logPath, casePath);
    r.wallSeconds = clock.wall();
    r.cpuSeconds = clock.cpu();
    // No record: the run is made again, from a clean state, when the study resumes.
    if (process::interrupted(status) || interruptSignal())
      throw Interrupted(casePath + ": " + solver + " interrupted");
    if (!process::succeeded(status)) {
      r.ok = false;
      r.message = solver + " " + process::describe(status) + " (log: " + logPath + ")";
      const auto died = foam::lastLoggedTime(logPath);
      r.failedAt = died ? scene.scales.fromTime(*died) : std::nan("");
    }

    MeasureOptions checked;
    checked.caseChecked = true;
    checked.against = o.against;
    Measured measured = measure(casePath, checked, log);
    if (measured.failures > 0) log << "wctgv: error: " << measured.firstMessage << "\n";
    if (measured.failures > 0 && r.ok) {
      // A solver that ends well but wrote NaN has blown up too; any other failure is the reader's.
      if (measured.firstCode != ExitCode::Numerical) std::rethrow_exception(measured.first);
      r.ok = false;
      r.message = measured.firstMessage;
    }
    // Histories are measured against the analytic solution alone.
    const metrics::AnalyticExact analytic(measured.scene.solutionParameters());
    summarise(r, measured.scene, measured.times, measured.history ? &*measured.history : nullptr,
              &analytic);
    if (!r.ok && !std::isfinite(r.failedAt)) r.failedAt = r.reachedTime;
    result.times = std::move(measured.times);
    return result;
  }

  Measured measure(const std::string& path, const MeasureOptions& o,
                   std::ostream& out) const override {
    const foam::CaseReader reader(path);
    Measured r = measuredScene(path, o, true, &reader, out);
    const auto written = reader.times();
    if (o.requireRun && (o.times == "all" || o.times == "latest") &&
        std::none_of(written.begin(), written.end(),
                     [](const foam::TimeDir& t) { return t.value > 0; }))
      throw InputError(path +
                       ": no time after 0 is written: run the solver first (wctgv run-case " +
                       path + " --solver openfoam)");
    const auto selected = foam::selectTimes(written, o.times);
    // errors.csv keeps every time measured so far: the earlier rows that this selection leaves
    // out are measured again with it, so that every row is of the same scene and code.
    std::vector<foam::TimeDir> earlier;
    for (double t : metrics::measuredTimes(resultsDir(path, o.against) + "/errors.csv"))
      for (const auto& w : written) {
        const double tw = r.scene.scales.fromTime(w.value);
        const bool chosen = std::any_of(selected.begin(), selected.end(),
                                        [&w](const foam::TimeDir& s) { return s.name == w.name; });
        if (!chosen && sameTime(tw, t) &&
            std::none_of(earlier.begin(), earlier.end(),
                         [&w](const foam::TimeDir& e) { return e.name == w.name; }))
          earlier.push_back(w);
      }
    const metrics::FvMesh fv(reader.mesh());
    std::vector<double> times;
    for (const auto& t : selected) times.push_back(r.scene.scales.fromTime(t.value));
    for (const auto& t : earlier) times.push_back(r.scene.scales.fromTime(t.value));
    const auto exact = exactSolution(o.against, r.scene.solutionParameters(), times, path, out);
    auto measureTime = [&](const foam::TimeDir& t, std::vector<metrics::TimeErrors>& into) {
      try {
        metrics::FieldSet f;
        f.U = reader.field(t, "U").values;
        f.p = reader.field(t, "p").values;
        if (reader.hasField(t, "rho")) f.rho = reader.field(t, "rho").values;
        into.push_back(metrics::timeErrors(r.scene, *exact, fv, f, r.scene.scales.fromTime(t.value),
                                           t.name, path + "/" + t.name));
      } catch (const Error& e) {
        // Reported once by the caller, as one line: the first failure, and how many more.
        r.failed(e);
      }
    };
    for (const auto& t : selected) measureTime(t, r.times);
    std::vector<metrics::TimeErrors> all = r.times;
    for (const auto& t : earlier) measureTime(t, all);
    std::sort(
        all.begin(), all.end(),
        [](const metrics::TimeErrors& a, const metrics::TimeErrors& b) { return a.time < b.time; });
    // A run where every time failed must not replace the results of an earlier, good one.
    // Against the spectral reference, which is at the written times alone, there is none.
    if (!r.times.empty() && o.against == metrics::Against::Analytic)
      r.history = centreHistory(path, reader, fv, r.scene, *exact, out);
    if (!r.times.empty())
      metrics::writeErrorFiles(path, resultsName(), solverName(r.scene), r.scene, all, *exact,
                               r.history ? &*r.history : nullptr);
    const long afterZero = std::count_if(r.times.begin(), r.times.end(),
                                         [](const metrics::TimeErrors& t) { return t.time > 0; });
    out << path << ": " << r.times.size() << " times, " << r.scene.cells << "x" << r.scene.cells
        << ", Ma " << formatNumber(r.scene.scales.mach) << ", acoustic noise "
        << (r.history ? scientificText(metrics::historyNoise(r.scene, *exact, *r.history)) + " (" +
                            std::to_string(r.history->size() - 1) + " steps)"
            : afterZero >= 2 ? scientificText(metrics::acousticNoise(r.scene, r.times))
                             : std::string("n/a (needs two times after 0)"))
        << " -> "
        << (r.times.empty() ? std::string("nothing written")
                            : resultsDir(path, o.against) + "/errors.csv")
        << (r.times.empty() || earlier.empty()
                ? std::string()
                : " (with " + std::to_string(all.size() - r.times.size()) +
                      " earlier time(s) measured again)")
        << "\n";
    return r;
  }
  bool contourFields(const std::string& casePath, const Scene& scene, double t,
                     const ContourGrid& grid, std::vector<double>& p,
                     std::vector<double>& omega) const override {
    return openfoamFields(casePath, scene, t, grid, p, omega);
  }

 private:
  int processes(const RunOptions& o) const { return count(o, "processes"); }
};

}  // namespace

const Runner& openfoamRunner() {
  static const OpenfoamRunner runner;
  return runner;
}

}  // namespace wctgv::run
