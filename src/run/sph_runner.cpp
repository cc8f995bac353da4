// The delta-SPH solver (sph/) as a runner: it steps in this process on the lattice of the case's
// scene, writes CASE/sph/<time>/ at each write time and is measured there, as it goes.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ostream>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "foam/case_reader.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/error_table.hpp"
#include "metrics/particle_errors.hpp"
#include "metrics/particle_vorticity.hpp"
#include "run/reference.hpp"
#include "run/runner.hpp"
#include "run/stopwatch.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/output.hpp"
#include "sph/solution.hpp"
#include "sph/solver.hpp"

namespace wctgv::run {
namespace {

// What the errors files call the solver (summary.json's "solver"), its scheme named.
std::string summaryName(const Scene& scene) {
  return "wctgv sph (" + sphScheme(scene.sph) + ")";
}

metrics::ParticleSamples samples(const Scene& scene, const sph::Particles& p) {
  metrics::ParticleSamples s{
      p.x, p.y, p.u, p.v, std::vector<double>(p.size()), p.rho, std::vector<double>(p.size())};
  for (std::size_t i = 0; i < p.size(); ++i) {
    s.p[i] = scene.scales.pressureOfDensity(p.rho[i]);
    s.volume[i] = p.m[i] / p.rho[i];
  }
  s.h = scene.sph.hOverDx / scene.cells;  // the solver's own smoothing length
  return s;
}

metrics::TimeErrors measureParticles(const Scene& scene, const metrics::Exact& exact,
                                     const sph::Particles& p, double t, const std::string& name) {
  return metrics::particleErrors(scene, exact, samples(scene, p), t, name);
}

// The time directories of an earlier run (a number, or a number.lastGood, holding a particles
// file): a rerun starts clean rather than mixing its times with those of a longer or
// interrupted run. Anything else the user keeps in CASE/sph/ stays.
void removeEarlierRun(const std::string& sphDir) {
  std::error_code ec;
  if (!fs::is_directory(sphDir, ec)) return;
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(sphDir, ec)) {
    std::string name = e.path().filename().string();
    if (name.size() > 9 && name.compare(name.size() - 9, 9, ".lastGood") == 0)
      name.resize(name.size() - 9);
    char* end = nullptr;
    std::strtod(name.c_str(), &end);
    if (!name.empty() && end && *end == '\0' && fs::is_regular_file(e.path() / "particles", ec))
      old.push_back(e.path());
  }
  for (const auto& p : old) {
    fs::remove_all(p, ec);
    if (ec) throw IoError(p.string() + ": cannot remove the earlier run's output: " + ec.message());
  }
}

// The particle solver's p and omega on the grid: exact point value + the Shepard interpolation
// of the particles' errors (the vorticity by the least-squares fit, as the metrics take it).
bool sphFields(const std::string& path, const Scene& scene, double t, const ContourGrid& g,
               std::vector<double>& p, std::vector<double>& omega) {
  const std::string file = path + "/sph/" + sph::timeName(scene.scales.toTime(t)) + "/particles";
  if (!fs::exists(file)) return false;
  double time = 0;
  const sph::Particles q = sph::readParticles(file, scene.scales, time);
  const std::size_t n = q.size();
  const analytic::Solution exact(sph::solutionParameters(scene));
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

class SphRunner : public Runner {
 public:
  std::string name() const override { return "sph"; }
  // The scheme in the name, wherever results appear: an Eulerian SPH is a mesh-like scheme, and
  // a reader of "sph" alone takes it for one whose particles move.
  std::string solverName(const Scene& scene) const override {
    return "sph (" + sphScheme(scene.sph) + ")";
  }
  std::string resultsName() const override { return "wctgv-sph"; }
  bool reads(const std::string& key) const override {
    return key.rfind("sph.", 0) == 0 || physicsKey(key);
  }
  std::vector<Setting> settings() const override {
    return {threadsSetting(),
            {"engine",
             Setting::Kind::Choice,
             "vector",
             "the particle solver's engine: vector, or reference (the scalar one the tests and the "
             "benchmark compare it against; results equal to round-off)",
             {"vector", "reference"}},
            {"with-errors",
             Setting::Kind::Switch,
             "false",
             "particles.vtp also carries the exact solution and the errors (for ParaView)",
             {}}};
  }

  void clear(const std::string& casePath) const override {
    fs::remove_all(casePath + "/sph");
    clearResults(casePath);
  }

  RunResult run(const std::string& casePath, const RunOptions& o, Observer& observer,
                std::ostream& out) const override {
    RunResult result{foam::readScene(casePath), {}, {}};
    const Scene& scene = result.scene;
    // The particles start from the scene, not from the case's files, but a case whose files
    // contradict its scene is not one case: the particle run is refused as the mesh run is.
    RunRecord& r = result.record;
    std::vector<metrics::TimeErrors>& times = result.times;
    const Stopwatch clock(RUSAGE_SELF);
    if (const int threads = count(o, "threads"); threads > 0) omp_set_num_threads(threads);
    sph::Solver solver(
        scene, setting(o, "engine") == "reference" ? sph::Engine::Reference : sph::Engine::Vector);
    const auto& s = scene.scales;
    const std::string outDir = casePath + "/sph/";
    const std::vector<double> writeTimes = scene.writeTimes();
    const auto exact =
        exactSolution(o.against, sph::solutionParameters(scene), writeTimes, casePath, out);

    // The ParaView arrays are the analytic solution's (sph/ knows no other).
    const analytic::Solution analyticSolution(sph::solutionParameters(scene));
    const analytic::Solution* withErrors =
        setting(o, "with-errors") == "true" ? &analyticSolution : nullptr;
    std::vector<std::pair<double, std::string>> series;  // particles.pvd
    auto record = [&](double t) {
      const std::string name = sph::timeName(s.toTime(t));
      sph::writeParticles(outDir + name, solver.particles(), s, t, withErrors);
      series.emplace_back(s.toTime(t), name);
      sph::writeSeries(outDir, series);
      times.push_back(measureParticles(scene, *exact, solver.particles(), t, name));
    };
    const Stopwatch stepping(RUSAGE_SELF);
    const long totalSteps = std::lround(scene.endTime / solver.timeStep());
    // The centre pressure at every step, against the analytic solution (the spectral reference
    // is at the write times alone).
    metrics::CentreHistory history;
    const bool sampling = o.against == metrics::Against::Analytic;
    auto sample = [&] {
      if (sampling)
        history.push_back(
            metrics::particleRow(scene, *exact, samples(scene, solver.particles()), solver.time()));
    };
    auto step = [&] {
      sample();
      throwIfInterrupted(casePath + ": sph");
      observer.step(solver.time(), scene.endTime, solver.steps(), totalSteps);
    };
    auto writeErrors = [&] {
      metrics::writeErrorFiles(casePath, resultsName(), summaryName(scene), scene, times, *exact,
                               sampling ? &history : nullptr);
    };
    removeEarlierRun(outDir);
    record(0.0);
    sample();
    try {
      for (std::size_t k = 1; k < writeTimes.size(); ++k) {
        const double t = writeTimes[k];
        solver.advance(t, step);
        record(t);
      }
    } catch (const Interrupted& e) {
      // Every time directory written is complete; measure those and say where it stopped.
      writeErrors();
      throw Interrupted(std::string(e.what()) + " at t = " + shortestText(solver.time()) +
                        " (step " + std::to_string(solver.steps()) + "); " +
                        std::to_string(times.size()) + " complete times kept in " + outDir +
                        ", measured in " + resultsDir(casePath, o.against) + "/");
    } catch (const NumericalError& e) {
      // Keep what was measured and the last good state: a blow-up is a result.
      const std::string name = sph::timeName(s.toTime(solver.time())) + ".lastGood";
      sph::writeParticles(outDir + name, solver.particles(), s, solver.time(), withErrors);
      writeErrors();
      r.ok = false;
      r.message = std::string(e.what()) + "; last good state in " + outDir + name;
      r.failedAt = e.time();
    }
    r.wallSeconds = clock.wall();
    r.cpuSeconds = clock.cpu();
    summarise(r, scene, times, sampling ? &history : nullptr, exact.get());
    if (!r.ok) return result;
    writeErrors();
    const double seconds = stepping.wall();
    const double pairs = static_cast<double>(solver.pairInteractions());
    out << casePath << ": " << solverName(scene) << " " << scene.cells << "x" << scene.cells
        << " particles, h/dx "
        << formatNumber(scene.sph.hOverDx) << ", delta " << formatNumber(scene.sph.delta) << " ("
        << toString(scene.sph.diffusion) << "), " << solver.steps() << " steps of dt "
        << fourDigits(solver.timeStep()) << " in " << fourDigits(seconds) << " s ("
        << fourDigits(pairs / seconds) << " pair interactions/s), acoustic noise "
        << fourDigits(r.acousticNoise) << " -> " << resultsDir(casePath, o.against)
        << "/errors.csv, particles in " << outDir << "\n";
    return result;
  }

  bool contourFields(const std::string& casePath, const Scene& scene, double t,
                     const ContourGrid& grid, std::vector<double>& p,
                     std::vector<double>& omega) const override {
    return sphFields(casePath, scene, t, grid, p, omega);
  }

  // The particles files a run wrote, measured again.
  Measured measure(const std::string& casePath, const MeasureOptions& o,
                   std::ostream& out) const override {
    Measured r = measuredScene(casePath, o, false, nullptr, out);
    const std::string dir = casePath + "/sph";
    const auto selected = foam::selectTimes(foam::listTimes(dir), o.times);
    std::vector<double> times;
    for (const auto& t : selected) times.push_back(r.scene.scales.fromTime(t.value));
    const auto exact =
        exactSolution(o.against, sph::solutionParameters(r.scene), times, casePath, out);
    for (const auto& t : selected) {
      try {
        double time = 0;
        const sph::Particles p =
            sph::readParticles(dir + "/" + t.name + "/particles", r.scene.scales, time);
        r.times.push_back(measureParticles(r.scene, *exact, p, time, t.name));
      } catch (const Error& e) {
        r.failed(e);
      }
    }
    const auto history = metrics::readCentreHistory(resultsDir(casePath, o.against));
    if (!r.times.empty())
      metrics::writeErrorFiles(casePath, resultsName(), summaryName(r.scene), r.scene, r.times, *exact,
                               history ? &*history : nullptr);
    out << casePath << ": " << solverName(r.scene) << ", " << r.times.size() << " times -> "
        << resultsDir(casePath, o.against) << "/errors.csv\n";
    return r;
  }
};

}  // namespace

const Runner& sphRunner() {
  static const SphRunner runner;
  return runner;
}

}  // namespace wctgv::run
