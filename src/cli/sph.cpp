#include "cli/sph.hpp"

#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/error_table.hpp"
#include "sph/output.hpp"
#include "sph/solver.hpp"

namespace wctgv::cli {
namespace {

metrics::TimeErrors measure(const Scene& scene, const sph::Particles& p, double t,
                            const std::string& name) {
  metrics::Samples num{p.u, p.v, std::vector<double>(p.size()), p.rho};
  for (std::size_t i = 0; i < p.size(); ++i) num.p[i] = (p.rho[i] - 1.0) / scene.scales.eps();
  return metrics::particleErrors(scene, p.x, p.y, num, p.m, t, name);
}

// The time directories of an earlier run (a number, or a number.lastGood, holding a particles
// file): a rerun starts clean rather than mixing its times with those of a longer or
// interrupted run. Anything else the user keeps in CASE/sph/ stays.
void removeEarlierRun(const std::string& sphDir) {
  namespace fs = std::filesystem;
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

}  // namespace

void setupSph(CLI::App& app) {
  auto o = std::make_shared<SphOptions>();
  CLI::App* sub = app.add_subcommand(
      "sph", "Run the delta-SPH solver on a case's scene and measure it like the mesh solver");
  sub->add_option("CASE", o->casePath, "a case written by `wctgv init`")->required();
  sub->add_option("--threads", o->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 4096));
  sub->add_flag("--progress", o->progress, "print the progress line even when not on a terminal");
  // Ctrl-C stops after the current step with what was written so far complete and measured.
  sub->callback([o]() {
    installInterruptHandlers();
    runSph(*o, std::cout, std::cerr);
  });
}

void runSph(const SphOptions& o, std::ostream& out, std::ostream& err,
            std::vector<metrics::TimeErrors>* measured) {
  const Scene scene = foam::readScene(o.casePath);
  if (o.threads > 0) omp_set_num_threads(o.threads);
  sph::Solver solver(scene);
  const auto& s = scene.scales;
  const std::string outDir = o.casePath + "/sph/";
  const long writes = std::lround(scene.endTime / scene.writeInterval);
  std::vector<metrics::TimeErrors> own;
  std::vector<metrics::TimeErrors>& times = measured ? *measured : own;
  times.clear();

  auto record = [&](double t) {
    const std::string name = sph::timeName(s.toTime(t));
    sph::writeParticles(outDir + name, solver.particles(), s, t);
    times.push_back(measure(scene, solver.particles(), t, name));
  };
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const bool showProgress = o.progress || ::isatty(2);
  double lastShown = 0.0;
  const long totalSteps = std::lround(scene.endTime / solver.timeStep());
  auto progress = [&] {
    const double now = elapsed();
    if (!showProgress || now < 2.0 || now - lastShown < 0.5) return;
    lastShown = now;
    const double rate = static_cast<double>(solver.steps()) / now;
    err << "\rsph: t = " << formatNumber(solver.time()) << " / " << formatNumber(scene.endTime)
        << ", step " << solver.steps() << " / " << totalSteps << ", " << static_cast<long>(rate)
        << " steps/s, ETA "
        << static_cast<long>(static_cast<double>(totalSteps - solver.steps()) / rate) << " s   "
        << std::flush;
  };

  auto step = [&] {
    throwIfInterrupted(o.casePath + ": sph");
    progress();
  };
  removeEarlierRun(outDir);
  record(0.0);
  try {
    for (long k = 1; k <= writes; ++k) {
      const double t = std::min(scene.endTime, static_cast<double>(k) * scene.writeInterval);
      solver.advance(t, step);
      record(t);
    }
  } catch (const Interrupted& e) {
    // Every time directory written is complete; measure those and say where it stopped.
    metrics::writeErrorFiles(o.casePath, "wctgv-sph", "wctgv sph", scene, times);
    if (showProgress && lastShown > 0) err << '\n';
    throw Interrupted(std::string(e.what()) + " at t = " + shortestText(solver.time()) + " (step " +
                      std::to_string(solver.steps()) + "); " + std::to_string(times.size()) +
                      " complete times kept in " + outDir + ", measured in " + o.casePath +
                      "/postProcessing/wctgv-sph/");
  } catch (const NumericalError& e) {
    // Keep what was measured and the last good state, then report where it broke.
    const std::string name = sph::timeName(s.toTime(solver.time())) + ".lastGood";
    sph::writeParticles(outDir + name, solver.particles(), s, solver.time());
    metrics::writeErrorFiles(o.casePath, "wctgv-sph", "wctgv sph", scene, times);
    if (showProgress && lastShown > 0) err << '\n';
    throw NumericalError(std::string(e.what()) + "; last good state in " + outDir + name, e.time());
  }
  if (showProgress && lastShown > 0) err << '\n';
  metrics::writeErrorFiles(o.casePath, "wctgv-sph", "wctgv sph", scene, times);
  const double seconds = elapsed();
  const double pairs = static_cast<double>(solver.pairInteractions());
  out << o.casePath << ": sph " << scene.cells << "x" << scene.cells << " particles, h/dx "
      << formatNumber(scene.sph.hOverDx) << ", delta " << formatNumber(scene.sph.delta) << " ("
      << toString(scene.sph.diffusion) << "), " << solver.steps() << " steps of dt "
      << formatNumber(solver.timeStep()) << " in " << formatNumber(seconds) << " s ("
      << formatNumber(pairs / seconds) << " pair interactions/s), acoustic noise "
      << formatNumber(metrics::acousticNoise(scene, times)) << "\n";
  out << "  time        U_L2        p_L2        ke_relerr   pCentre_relerr\n";
  for (const auto& t : times) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-11s %.4e  %.4e  %.4e  %.4e\n", t.timeName.c_str(), t.U.l2,
                  t.p.l2, t.keRelError, t.pCentreRelError);
    out << line;
  }
  out << "  -> " << o.casePath << "/postProcessing/wctgv-sph/errors.csv, particles in " << outDir
      << "\n";
}

}  // namespace wctgv::cli
