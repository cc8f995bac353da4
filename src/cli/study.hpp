// `wctgv study SPEC DIR`: expands a study spec (a file or a built-in name) into cases, runs both
// solvers on them in parallel up to the machine's cores, and collects the metrics; a rerun
// resumes. `wctgv run-case CASE --solver S` is one run of it, the line of its job list.
#pragma once

#include <iosfwd>
#include <map>
#include <string>

namespace CLI {
class App;
}

namespace wctgv::cli {

struct StudyOptions {
  std::string spec, dir;
  int cores = 0, sphThreads = 1;
  bool force = false, emitJobs = false;
  bool keep = false;          // another spec: the cases it no longer has to DIR/kept/
  bool allowLong = false;     // cases of more than 1e6 time steps
  bool progress = false;      // the progress line even when stderr is not a terminal
  std::string print;          // --print NAME: the built-in spec's text
  bool listBuiltins = false;  // --print without NAME
};

struct RunCaseOptions {
  std::string casePath, solver;
  std::string against = "analytic";
  // The solvers' own settings given (run::Setting), by name: only the chosen solver's may be.
  std::map<std::string, std::string> settings;
};

void setupStudy(CLI::App& app);
void runStudy(const StudyOptions& options, std::ostream& out, std::ostream& err);
void setupRunCase(CLI::App& app);
void runRunCase(const RunCaseOptions& options, std::ostream& out);

}  // namespace wctgv::cli
