// What a study's results must show: the `expect` block of a spec (or of a file given to
// `wctgv report --expect FILE`), checked against a finished study.
//
//   expect
//   {
//       headline64 { measure noiseRatio; solver sonicLiquidFoam; cells 64; max 0.3; }
//       sphOrder   { measure order; norm U_L2; solver sph; initialState wc; min 1.8; }
//       energy     { measure keChange; solver sph; maxAbs 0.01; }
//       accuracy   { measure error; norm U_L2rel; solver openfoam; cells 64; max 1e-3; }
//   }
//
// Every run or group the selectors pick must meet the bound, and an expectation that picks
// nothing fails: a CI gate that passes on no data would hide a broken study. The measures are
// computed from the files the report reads (summary.json, results.csv, each run's errors
// summary.json) by the same rules as the report's findings (scripts/wctgv_report/measures.py),
// so a check and the finding beside it give the same number.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foam/dictionary.hpp"

namespace wctgv::study {

struct Spec;

enum class Measure {
  NoiseRatio,    // wc over classic acoustic noise of a pair alike in all else
  Order,         // the observed order of a norm over the cells of a group (summary.json orders)
  KeChange,      // ke(latest) / ke(0) - 1 of a run
  Error,         // a norm at the latest time of a run
  AccurateRuns,  // the fraction of a solver's runs the stability map calls accurate
};
const std::vector<std::string>& measureNames();
std::string toString(Measure m);

struct Selector {
  std::string key;    // "solver" or a scene key as `vary` names it (sph.motion)
  std::string value;  // solver: a runner or solver name; else the key's value as results write it
};

struct Expectation {
  std::string name;
  std::string file;
  long line = 0;
  Measure measure = Measure::Error;
  std::string norm;  // Order, Error
  std::vector<Selector> where;
  std::optional<double> min, max, maxAbs;
  std::string boundText() const;  // "max 0.3", "min 1.8, max 2.5", "maxAbs 0.01"
  bool meets(double v) const;     // false for NaN
};

// The expectations of an `expect { name { ... } ... }` block, checked against the spec's scene
// keys, solvers and the norms there are: InputError at the line of anything unknown or malformed.
std::vector<Expectation> parseExpectations(const foam::Dictionary& block, const Spec& spec);
// A file holding an `expect` block and nothing else (`wctgv report --expect FILE`).
std::vector<Expectation> readExpectFile(const std::string& path, const Spec& spec);

// One run or group an expectation picked and what it measured.
struct Measured {
  std::string solver;             // the solver name results carry
  std::vector<std::string> runs;  // "solver case" of each run it is made from
  double value = 0;               // NaN where it could not be measured (a run not ok)
  std::string note;               // why not, where it could not
  bool passed = false;
};

struct CheckResult {
  Expectation expectation;
  std::vector<Measured> groups;
  bool passed = false;
  std::string message;  // one line: the measured value(s), the bound, the runs
};

// Checks each expectation against the study in `studyDir` (its summary.json, results.csv and
// the runs' errors summaries); `spec` is the study's own (for the runners of its runs).
// InputError naming the file when the study's files are malformed.
std::vector<CheckResult> checkExpectations(const std::string& studyDir, const Spec& spec,
                                           const std::vector<Expectation>& expectations);

// The results as JUnit XML: one testsuite named after the study, a testcase per expectation, a
// <failure> with the message where it failed.
std::string junitXml(const std::string& study, const std::vector<CheckResult>& results);
// The results as JSON, for the report's "Checks" section and its "At a glance" table.
std::string checksJson(const std::vector<CheckResult>& results);

}  // namespace wctgv::study
