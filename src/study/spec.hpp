// A study: a small spec in the OpenFOAM dictionary syntax that the toolkit already parses,
// expanded into cases (one Scene each) and the solvers that run them.
//
//   name     mach;                          // optional: the file's stem
//   title    "Classic vs wc across Mach";   // optional
//   scene    { reynolds inf; cells 64; endTime 1; sph { shifting true; } }   // over the defaults
//   vary     { mach (0.05 0.1 0.2); initialState (classic wc); }   // every combination
//   solvers  (openfoam sph);                // openfoam: the scene's OpenFOAM solver
//   settings { processes 2; threads 1; }    // the runners' own (run::Setting), to each job
//   figures  (centrePressure ke);           // what `wctgv report` draws
//   expect   { headline { measure noiseRatio; cells 64; max 0.3; } }   // see expect.hpp
//
// Keys in `scene` and `vary` are those of system/wctgvDict (sph.* for the sph block), so a
// typo fails at its line as it does there.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "foam/dictionary.hpp"
#include "metrics/exact.hpp"
#include "scene/scene.hpp"
#include "study/expect.hpp"

namespace wctgv::study {

// The figures `wctgv report` knows, by their names in a spec.
const std::vector<std::string>& figureNames();

struct Axis {
  std::string key;  // wctgvDict key, "sph.<key>" inside the sph block
  long line = 0;
  std::vector<foam::Token> values;
};

struct Spec {
  std::string file;  // where it came from, for messages ("builtin:mach" for a built-in)
  std::string text;  // as read: kept in the study directory, compared when a study resumes
  std::string name, title;
  foam::Dictionary scene;  // a default wctgvDict with the spec's scene {} laid over it
  std::vector<Axis> vary;
  std::vector<std::string> solvers;  // runner names (run/runner.hpp); all when not given
  // The runners' settings (run/runner.hpp) by name, as `settings { }` gives them: each job's
  // runner takes those it has, over the study's own defaults (StudyOptions::sphThreads).
  std::map<std::string, std::string> settings;
  std::vector<std::string> figures;
  // What every run is measured against (`against spectral;`): its errors and records are read
  // from the runner's results directory for that solution.
  metrics::Against against = metrics::Against::Analytic;
  // What `wctgv report` checks the results against (exit 7 where one is not met).
  std::vector<Expectation> expect;
};

struct Case {
  std::string name;  // "mach-0.1_initialState-wc": the varied values, "base" when none
  Scene scene;
  std::vector<std::pair<std::string, std::string>> varied;  // key, value as written
  std::vector<std::string> solvers;                         // the runners that run it
  metrics::Against against = metrics::Against::Analytic;    // the spec's
  bool runs(const std::string& solver) const;
};

// InputError naming file, line and entry on anything malformed or unknown.
Spec parseSpec(std::string_view text, const std::string& file);
// A built-in study by name (see builtin.hpp), else a spec file.
Spec loadSpec(const std::string& nameOrPath);

// Every combination of the varied values, the first axis varying slowest. A solver runs a case
// only where the keys it ignores (Runner::reads) are at their first value, so no run is made
// twice; a case no solver runs is left out.
std::vector<Case> expand(const Spec& spec);

}  // namespace wctgv::study
