// The spectral reference (reference/) as a runner: the scene's equations solved with N = cells
// Fourier modes per direction, no discretisation error beyond its own spectral truncation, then
// sampled on the scene's N x N cells (their averages when the scene's cells hold averages) and
// measured with the mesh solver's metrics, but for the centre pressure, its own point value.
// Against the analytic solution its errors are that solution's model error; against the spectral
// reference (64 modes) its own truncation error, so in a work-precision study it is the third curve
// beside the mesh and the particle solver.
#include <ostream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "foam/case_reader.hpp"
#include "foam/format.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/error_table.hpp"
#include "metrics/fv_mesh.hpp"
#include "run/reference.hpp"
#include "run/runner.hpp"
#include "run/stopwatch.hpp"

namespace wctgv::run {
namespace {

const char* const summaryName = "wctgv reference";

// The scene's write times as time directories would name them.
std::vector<foam::TimeDir> writeTimes(const Scene& scene) {
  std::vector<foam::TimeDir> times;
  for (double t : scene.writeTimes()) {
    const double value = scene.scales.toTime(t);
    times.push_back({t == 0.0 ? std::string("0") : foam::number(value), value});
  }
  return times;
}

class SpectralRunner : public Runner {
 public:
  std::string name() const override { return "spectral"; }
  std::string solverName(const Scene&) const override { return "spectral"; }
  std::string resultsName() const override { return "wctgv-reference-errors"; }
  // The physics and the sampling on the cells; not the numerics of the other solvers.
  bool reads(const std::string& key) const override {
    return key == "cellValue" || physicsKey(key);
  }

  // The results and this runner's own solution, so that a run solves (and is timed) again; the
  // 64-mode reference other runners are measured against stays.
  void clear(const std::string& casePath) const override {
    clearResults(casePath);
    const Scene scene = foam::readScene(casePath);
    fs::remove(referenceCachePath(casePath, scene.solutionParameters(), modes(scene), false));
  }

  RunResult run(const std::string& casePath, const RunOptions& o, Observer& /*observer*/,
                std::ostream& log) const override {
    RunResult result{foam::readScene(casePath), {}, {}};
    const Stopwatch clock(RUSAGE_SELF);
    solved(casePath, result.scene, log);
    result.record.wallSeconds = clock.wall();
    result.record.cpuSeconds = clock.cpu();
    // Its own state at every step, against the analytic solution: a second pass, untimed (a
    // measurement), whose centre.csv measure() keeps.
    const metrics::AnalyticExact analytic(result.scene.solutionParameters());
    std::optional<metrics::CentreHistory> history;
    if (o.against == metrics::Against::Analytic) {
      reference::Options options;
      options.modes = modes(result.scene);
      history = metrics::referenceHistory(result.scene.solutionParameters(), options,
                                          result.scene.writeTimes(), analytic);
      fs::create_directories(resultsDir(casePath));
      writeFileAtomic(resultsDir(casePath) + "/centre.csv", metrics::centreCsv(*history));
    }
    MeasureOptions mo;
    mo.against = o.against;
    mo.caseChecked = true;
    Measured m = measure(casePath, mo, log);
    if (m.failures > 0) std::rethrow_exception(m.first);
    result.times = std::move(m.times);
    summarise(result.record, result.scene, result.times, history ? &*history : nullptr, &analytic);
    return result;
  }

  Measured measure(const std::string& casePath, const MeasureOptions& o,
                   std::ostream& log) const override {
    const foam::CaseReader reader(casePath);
    Measured r = measuredScene(casePath, o, false, &reader, log);
    const Scene& scene = r.scene;
    const auto selected = foam::selectTimes(writeTimes(scene), o.times);
    std::vector<double> times;
    for (const auto& t : selected) times.push_back(scene.scales.fromTime(t.value));
    const auto numeric = solved(casePath, scene, log);
    const auto exact = exactSolution(o.against, scene.solutionParameters(), times, casePath, log);
    const metrics::FvMesh fv(reader.mesh());
    const auto& g = fv.geometry();
    const std::size_t n = fv.cells();
    std::vector<double> x(n), y(n);
    for (std::size_t c = 0; c < n; ++c) {
      x[c] = scene.scales.fromLength(g.cellCentres[3 * c]);
      y[c] = scene.scales.fromLength(g.cellCentres[3 * c + 1]);
    }
    const double width = scene.cellValue == CellValue::Average ? scene.cellSize() : 0.0;
    const auto& s = scene.scales;
    for (std::size_t k = 0; k < selected.size(); ++k) {
      try {
        std::vector<double> u(n), v(n), p(n), rho(n);
        numeric->evaluate(times[k], x.data(), y.data(), n, width, width,
                          {u.data(), v.data(), p.data(), rho.data(), nullptr});
        metrics::FieldSet f{std::vector<double>(3 * n), std::vector<double>(n),
                            std::vector<double>(n)};
        for (std::size_t c = 0; c < n; ++c) {
          f.U[3 * c] = s.toVelocity(u[c]);
          f.U[3 * c + 1] = s.toVelocity(v[c]);
          f.p[c] = s.toPressure(p[c]);
          f.rho[c] = s.toDensity(rho[c]);
        }
        metrics::TimeErrors t =
            metrics::timeErrors(scene, *exact, fv, f, times[k], selected[k].name,
                                casePath + " (spectral, t = " + selected[k].name + ")");
        // A perfect solver's centre pressure is its own point value there: reconstructed from
        // the cells it would carry the cells' interpolation error (1e-2 on 16^2), read as noise,
        // and hide the initial state's (the benchmark's headline without discretisation error).
        t.pCentre = numeric->centrePressure(times[k]);
        t.pCentreRelError = (t.pCentre - t.pCentreExact) / t.pCentreExact;
        r.times.push_back(std::move(t));
      } catch (const Error& e) {
        r.failed(e);
      }
    }
    const auto history = metrics::readCentreHistory(resultsDir(casePath, o.against));
    if (!r.times.empty())
      metrics::writeErrorFiles(casePath, resultsName(), summaryName, scene, r.times, *exact,
                               history ? &*history : nullptr);
    log << casePath << ": spectral, " << scene.cells << "^2 modes, " << r.times.size()
        << " times -> " << resultsDir(casePath, o.against) << "/errors.csv\n";
    return r;
  }

 private:
  static int modes(const Scene& scene) { return std::max(12, scene.cells); }
  // The solution with N = cells modes (at least 12) at every write time, cached in the case; no
  // self-check, which would be the run's cost four times over.
  std::unique_ptr<metrics::Exact> solved(const std::string& casePath, const Scene& scene,
                                         std::ostream& log) const {
    reference::Options options;
    options.modes = modes(scene);
    return exactSolution(metrics::Against::Spectral, scene.solutionParameters(), scene.writeTimes(),
                         casePath, log, options, false);
  }
};

}  // namespace

const Runner& spectralRunner() {
  static const SpectralRunner runner;
  return runner;
}

}  // namespace wctgv::run
