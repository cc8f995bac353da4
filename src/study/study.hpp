// A study on disk and its runs:
//
//   DIR/study.dict          the spec as given (a rerun with another spec keeps the cases whose
//                           scene it still has, see prepare)
//   DIR/cases/<case>/       one `wctgv init` case per combination; both solvers run in it
//   DIR/jobs.txt            the runs still to make, one shell command a line (--emit-jobs)
//   DIR/results.csv         a row per run and written time: parameters, times, every error
//   DIR/summary.json        a record per run, observed orders; what `wctgv report` reads
//
// A run is finished when its record exists (run/record.hpp): a rerun of the study skips it, so an
// interrupted study resumes where it stopped.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "run/runner.hpp"
#include "study/spec.hpp"

namespace wctgv::study {

struct Job {
  std::string casePath;
  const run::Runner* runner;
  metrics::Against against = metrics::Against::Analytic;  // where its record is written
  int slots = 1;                                          // cores it occupies
  std::vector<std::string> argv;                          // `wctgv run-case ...`
  double endTime = 0;                                     // the scene's, dimensionless
  std::string command() const;  // argv as one shell-quoted line
};

struct StudyOptions {
  int cores = 0;           // cores to fill with jobs; 0: the machine's
  int sphThreads = 1;      // threads of each SPH (or external) run, under a spec's `threads`: one
                           // core each by default, as runs in parallel scale better than threads
                           // within one
  bool force = false;      // start over: remove DIR, every finished run included
  bool keep = false;       // another spec: move the cases it no longer has to DIR/kept/
  bool allowLong = false;  // cases of more than 1e6 time steps (foam::kMaxSteps), as init's flag
  std::string executable;  // the wctgv that runs the jobs; empty: this process's executable
  // Where the progress line goes while runs are in flight (runs done/running/left, each
  // running run's simulated time, an ETA); null: none. `redraw`: one line redrawn in place
  // about every second (a terminal), else a line every 10 s (a log).
  std::ostream* progress = nullptr;
  bool redraw = false;
  double progressEvery = 0;  // seconds between progress lines; 0: 1 redrawn, 10 in a log
};

// Makes DIR (and the cases not made yet) for the spec; UsageError when DIR holds something that
// is not a study, unless force. A study of another spec keeps every case whose scene the spec
// still has, with its finished runs, and drops (or with keep moves to DIR/kept/) the others,
// saying so on `out`; with force it starts over. The cases in expansion order.
std::vector<Case> prepare(const Spec& spec, const std::string& dir, const StudyOptions& options,
                          std::ostream& out);
// The runs of the cases without a record, each with the spec's settings its runner has (over
// the study's own threads per run).
std::vector<Job> pendingJobs(const Spec& spec, const std::vector<Case>& cases,
                             const std::string& dir, const StudyOptions& options);
// Runs the jobs, up to `cores` slots at a time, each one's output in CASE/log.run-<solver>;
// prints a line as each ends, and the progress line to options.progress. A running run's
// simulated time is read from its log: OpenFOAM's last "Time = " line, the particle solver's
// last "progress t = " line (run-case prints one a second). Returns how many failed to produce a
// record.
int runJobs(const std::vector<Job>& jobs, const StudyOptions& options, std::ostream& out);
// A running run as the progress line sees it: seconds since it started, and the simulated time it
// has reached (< 0 while not known) of its end time.
struct RunProgress {
  double elapsed = 0, reached = -1, endTime = 0;
};
// The progress line's ETA in seconds: each running run's remaining time from its rate so far;
// the `left` runs not started each take the mean wall time of the finished ones (else of the
// running ones' projected totals), spread over the slots the runs fill. None while nothing is
// known to estimate from.
std::optional<double> secondsLeft(const std::vector<RunProgress>& running,
                                  const std::vector<double>& finishedWalls, std::size_t left,
                                  int cores);
// Writes results.csv and summary.json from the records and errors.csv files there are.
void collect(const Spec& spec, const std::vector<Case>& cases, const std::string& dir,
             const std::string& command, std::ostream& out);

}  // namespace wctgv::study
