#include "cli/sph.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/norm_table.hpp"
#include "run/runner.hpp"

namespace wctgv::cli {
namespace {

// "sph: t = ... / ..., step ... / ..., N steps/s, ETA ... s" on one line, redrawn at most twice a
// second once the run has taken 2 s.
class ProgressLine : public run::Observer {
 public:
  ProgressLine(std::ostream& err, bool show) : err_(err), show_(show) {}
  void step(double time, double endTime, long steps, long totalSteps) override {
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (!show_ || now < 2.0 || now - lastShown_ < 0.5) return;
    lastShown_ = now;
    const double rate = static_cast<double>(steps) / now;
    err_ << "\rsph: t = " << fourDigits(time) << " / " << formatNumber(endTime) << ", step "
         << steps << " / " << totalSteps << ", " << static_cast<long>(rate) << " steps/s, ETA "
         << static_cast<long>(static_cast<double>(totalSteps - steps) / rate) << " s   "
         << std::flush;
  }
  // Ends the line, if one was drawn.
  void end() {
    if (show_ && lastShown_ > 0) err_ << '\n';
  }

 private:
  std::ostream& err_;
  bool show_;
  double lastShown_ = 0.0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace

void setupSph(CLI::App& app) {
  auto o = std::make_shared<SphOptions>();
  CLI::App* sub = app.add_subcommand(
      "sph",
      "Run the delta-SPH solver on a case's scene and measure it like the mesh solver (after the "
      "case check of docs/cases.md)");
  sub->add_option("CASE", o->casePath, "a case written by `wctgv init`")->required();
  sub->add_option("--threads", o->threads, "OpenMP threads (default: all cores)")
      ->check(CLI::Range(0, 4096));
  sub->add_flag("--progress", o->progress, "print the progress line even when not on a terminal");
  sub->add_option("--shifting", o->shifting,
                  "particle shifting of Lagrangian particles (sph.motion lagrangian), written "
                  "into the case's wctgvDict (sph.shifting)")
      ->check(CLI::IsMember({"on", "off"}));
  sub->add_option("--diffusion", o->diffusion,
                  "density diffusion, written into the case's wctgvDict (sph.diffusion)")
      ->check(CLI::IsMember({"none", "molteniColagrossi", "antuono"}));
  sub->add_option("--disorder", o->disorder,
                  "start displaced from the lattice by up to this times dx, written into the "
                  "case's wctgvDict (sph.disorder)")
      ->check(CLI::Range(0.0, 0.5));
  sub->add_option("--seed", o->seed,
                  "the disordered start's random seed, written into the case's wctgvDict "
                  "(sph.seed)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--against", o->against,
                  "measure against analytic (the first-order solution) or spectral (the full "
                  "equations; errors in CASE/postProcessing/wctgv-sph-spectral/)")
      ->capture_default_str();
  addSettings(*sub, run::runner("sph", "sph"), o->settings);
  // Ctrl-C stops after the current step with what was written so far complete and measured.
  sub->callback([o]() {
    installInterruptHandlers();
    runSph(*o, std::cout, std::cerr);
  });
}

void runSph(const SphOptions& o, std::ostream& out, std::ostream& err) {
  const metrics::Against against = metrics::parseAgainst(o.against, "--against");
  if (!o.shifting.empty() || !o.diffusion.empty() || o.disorder || o.seed) {
    // Checked before --shifting or --diffusion rewrite wctgvDict: a refused case is left as it
    // was (runCase checks the rewritten one again).
    run::checkCase(o.casePath, foam::readScene(o.casePath), foam::sceneDictPath(o.casePath), true,
                   out);
    Scene scene = foam::readScene(o.casePath);
    // Eulerian particles do not move, so there is nothing to shift: a flag that would change
    // nothing is refused rather than written.
    if (!o.shifting.empty() && scene.sph.motion == ParticleMotion::Eulerian)
      throw UsageError("--shifting: shifting moves Lagrangian particles, but " +
                       foam::sceneDictPath(o.casePath) +
                       " has sph.motion eulerian (set motion lagrangian in its sph block first)");
    if (!o.shifting.empty()) scene.sph.shifting = o.shifting == "on";
    if (!o.diffusion.empty())
      scene.sph.diffusion = parseDensityDiffusion(o.diffusion, "--diffusion");
    if (o.disorder) scene.sph.disorder = *o.disorder;
    if (o.seed) scene.sph.seed = *o.seed;
    foam::writeScene(o.casePath, scene);
  }
  run::RunOptions ro;
  ro.against = against;
  ro.settings = o.settings;
  // Its own --threads, which takes 0 (OpenMP's default), the runner's default.
  if (o.threads > 0) ro.settings["threads"] = std::to_string(o.threads);
  ProgressLine progress(err, o.progress || ::isatty(2));
  run::RunResult r;
  try {
    // As `run-case --solver sph` runs it: checked, cleared, run, its record written last.
    r = run::runCase(run::runner("sph", "sph"), o.casePath, ro, progress, out);
  } catch (...) {
    progress.end();
    throw;
  }
  progress.end();
  out << metrics::timesTable(r.times);
  if (!r.record.ok) throw NumericalError(r.record.message, r.record.failedAt);
}

}  // namespace wctgv::cli
