// The three modes of `wctgv errors` (cli/errors.hpp), each in its own file: one OpenFOAM case
// (errors_cases.cpp), several of one scene and their orders (errors_convergence.cpp), and another
// code's particle files against the scene of one case (errors_particles.cpp). cli/errors.cpp
// picks the mode and refuses the flags it does not take before any of these runs.
#pragma once

#include <exception>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cli/errors.hpp"
#include "core/error.hpp"
#include "metrics/norm_table.hpp"
#include "run/runner.hpp"

namespace wctgv::cli::errors {

// Whether any of the flags that give the scene of a case without system/wctgvDict (--mach, ...)
// is given; cli/errors.cpp's flag table says which they are.
bool sceneFlagsGiven(const ErrorsOptions& o);

// ---- OpenFOAM cases, one or several (errors_cases.cpp) ----

// What is checked before anything is measured, so that a bad flag or a missing case leaves no
// errors.csv written for the cases before it.
struct CaseSet {
  metrics::Against against;
  const run::Runner& openfoam;
};
CaseSet checkCases(const ErrorsOptions& o);

struct Measurements {
  std::vector<run::Measured> cases;  // in the order of o.cases, each with its times
  int failures = 0;                  // times that could not be measured, over all cases
  std::optional<ExitCode> firstCode;
  std::string firstMessage;
  std::exception_ptr first;  // rethrown as it is when it was the only failure
};
// Each case measured and its table printed; a time that fails is counted, not thrown.
Measurements measureCases(const ErrorsOptions& o, const CaseSet& set, std::ostream& out);
// The failures counted, as one error (none: returns).
void throwFailures(const Measurements& m);

void runOneCase(const ErrorsOptions& o, std::ostream& out);

// ---- several cases: their orders (errors_convergence.cpp) ----
void runConvergence(const ErrorsOptions& o, std::ostream& out);

// ---- another code's particle files (errors_particles.cpp) ----
void runParticleFiles(const ErrorsOptions& o, std::ostream& out);

}  // namespace wctgv::cli::errors
