// A study's runs as jobs: one `wctgv run-case` each for every case and solver without a record,
// run up to the machine's cores at a time (the job pool), with a progress line while they run.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "run/runner.hpp"
#include "study/options.hpp"
#include "study/spec.hpp"

namespace wctgv::study {

struct Job {
  std::string casePath;
  const run::Runner* runner;
  metrics::Against against = metrics::Against::Analytic;  // where its record is written
  int slots = 1;                                          // cores it occupies
  std::vector<std::string> argv;                          // `wctgv run-case ...`
  double endTime = 0;                                     // the scene's, dimensionless
  std::string command() const;                            // argv as one shell-quoted line
};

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

}  // namespace wctgv::study
