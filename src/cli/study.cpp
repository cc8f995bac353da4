#include "cli/study.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "metrics/norm_table.hpp"
#include "run/runner.hpp"
#include "study/builtin.hpp"
#include "study/lock.hpp"
#include "study/spec.hpp"
#include "study/study.hpp"

namespace wctgv::cli {
namespace {

// "progress t = T" in run-case's log about once a second (an in-process solver's steps): what
// `wctgv study` reads for its progress line.
class ProgressLog : public run::Observer {
 public:
  explicit ProgressLog(std::ostream& out) : out_(out) {}
  void step(double time, double, long, long) override {
    const auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - last_).count() < 1.0) return;
    last_ = now;
    out_ << "progress t = " << shortestText(time) << "\n" << std::flush;
  }

 private:
  std::ostream& out_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

void setupStudy(CLI::App& app) {
  auto o = std::make_shared<StudyOptions>();
  std::string builtins;
  for (const auto& n : study::builtinNames()) builtins += (builtins.empty() ? "" : ", ") + n;
  CLI::App* sub =
      app.add_subcommand("study", "Run a study (a spec file or a built-in: " + builtins +
                                      ") into DIR: cases, both solvers, metrics; a rerun resumes");
  sub->add_option("SPEC", o->spec, "spec file or built-in study name");
  sub->add_option("DIR", o->dir, "study directory");
  sub->add_option("--cores", o->cores, "cores to fill with runs (default: all)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--sph-threads", o->sphThreads,
                  "threads of each SPH or external run, where the spec's settings give none")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_flag("--force", o->force,
                "start over: remove DIR first, finished runs included (without it a rerun "
                "resumes, and another spec keeps the runs of its unchanged scenes)");
  sub->add_flag("--keep", o->keep,
                "with another spec: move the cases it no longer has to DIR/kept/ instead of "
                "removing them");
  sub->add_flag("--allow-long", o->allowLong,
                "make cases of more than 1e6 time steps (refused otherwise, as by `wctgv init`)");
  sub->add_flag("--emit-jobs", o->emitJobs,
                "make the cases and write DIR/jobs.txt (a shell command a line) instead of "
                "running them; a later `wctgv study SPEC DIR` collects");
  CLI::Option* print =
      sub->add_option(
             "--print", o->print,
             "print a built-in study's spec and exit; without NAME, list them (" + builtins + ")")
          ->expected(0, 1);
  sub->add_flag("--progress", o->progress,
                "print the progress line (runs done/running/left, simulated times, ETA) even "
                "when stderr is not a terminal: then a line every 10 s");
  sub->callback([o, print]() {
    o->listBuiltins = print->count() > 0 && o->print.empty();
    installInterruptHandlers();
    runStudy(*o, std::cout, std::cerr);
  });
}

void runStudy(const StudyOptions& o, std::ostream& out, std::ostream& err) {
  std::string builtins;
  for (const auto& n : study::builtinNames()) builtins += (builtins.empty() ? "" : ", ") + n;
  if (o.listBuiltins) {
    out << "built-in studies: " << builtins << " (wctgv study --print NAME shows one)\n";
    return;
  }
  if (!o.print.empty()) {
    const char* text = study::builtinSpec(o.print);
    if (!text)
      throw UsageError("--print: no built-in study '" + o.print + "'; built-in: " + builtins);
    out << text;
    return;
  }
  if (o.spec.empty() || o.dir.empty()) throw UsageError("study: expected SPEC and DIR");
  const study::Spec spec = study::loadSpec(o.spec);
  study::StudyOptions so;
  so.cores = o.cores;
  so.sphThreads = o.sphThreads;
  so.force = o.force;
  so.keep = o.keep;
  so.allowLong = o.allowLong;
  const bool terminal = ::isatty(2) != 0;
  so.progress = o.progress || terminal ? &err : nullptr;
  so.redraw = terminal;
  // Held until the study returns or throws (an interrupt included); see study/lock.hpp.
  const study::StudyLock lock(o.dir, err);
  const auto cases = study::prepare(spec, o.dir, so, out);
  const auto jobs = study::pendingJobs(spec, cases, o.dir, so);
  if (o.emitJobs) {
    std::string text;
    for (const auto& j : jobs) text += j.command() + "\n";
    writeFileAtomic(o.dir + "/jobs.txt", text);
    out << o.dir << ": " << cases.size() << " cases, " << jobs.size() << " runs to make in "
        << o.dir << "/jobs.txt (e.g. parallel -j 8 < " << o.dir
        << "/jobs.txt, or one line per Slurm array task); then `wctgv study " << o.spec << " "
        << o.dir << "` collects\n";
    return;
  }
  out << o.dir << ": " << cases.size() << " cases, " << jobs.size() << " runs to make"
      << (jobs.empty() ? " (all finished)" : "") << "\n";
  out.flush();
  const int failures = study::runJobs(jobs, so, out);
  study::collect(spec, cases, o.dir, "wctgv study " + o.spec + " " + o.dir, out);
  out << "report: wctgv report " << o.dir << "\n";
  if (failures > 0)
    throw ExternalError(std::to_string(failures) +
                        " run(s) ended without a result; see the logs named above");
}

void setupRunCase(CLI::App& app) {
  auto o = std::make_shared<RunCaseOptions>();
  CLI::App* sub = app.add_subcommand(
      "run-case",
      "Run one solver on a case and measure it: one line of a study's job list (after the case "
      "check of docs/cases.md; CASE may be relative)");
  sub->add_option("CASE", o->casePath, "a case written by `wctgv init` or a study")->required();
  sub->add_option("--solver", o->solver,
                  "openfoam (the scene's solver), sph, spectral (the reference) or external "
                  "(the scene's external block)")
      ->required();
  // Each solver's own settings, as its runner declares them (its name in the help).
  for (const run::Runner* r : run::runners()) addSettings(*sub, *r, o->settings);
  sub->add_option("--against", o->against, "measure against analytic or spectral")
      ->capture_default_str();
  sub->callback([o]() {
    installInterruptHandlers();
    runRunCase(*o, std::cout);
  });
}

void runRunCase(const RunCaseOptions& o, std::ostream& out) {
  const run::Runner& runner = run::runner(o.solver, "--solver");
  run::RunOptions ro;
  ro.against = metrics::parseAgainst(o.against, "--against");
  for (const auto& [name, value] : o.settings) {
    const auto own = runner.settings();
    if (std::none_of(own.begin(), own.end(), [&](const run::Setting& s) { return s.name == name; }))
      throw UsageError("--" + name + ": not a setting of --solver " + o.solver);
    ro.settings[name] = value;
    runner.setting(ro, name);  // a value the setting does not take fails here, before the run
  }
  ProgressLog progress(out);
  const run::RunResult result = run::runCase(runner, o.casePath, ro, progress, out);
  const run::RunRecord& r = result.record;
  out << metrics::timesTable(result.times);
  out << o.casePath << " " << o.solver << ": " << (r.ok ? "ok" : "failed: " + r.message) << ", "
      << fourDigits(r.wallSeconds) << " s wall, " << fourDigits(r.cpuSeconds) << " s CPU -> "
      << runner.resultsDir(o.casePath, ro.against) << "/run\n";
}

}  // namespace wctgv::cli
