// A solver as the toolkit drives it: every solver (OpenFOAM, SPH, ...) is a Runner, found by its
// name in one table, the way OpenFOAM selects its models at run time. `wctgv run-case`,
// `wctgv sph`, `wctgv errors` and `wctgv study` reach a solver only through this interface, so a
// new solver is a new runner file (and its line in runners.cpp) beside its engine.
#pragma once

#include <exception>
#include <functional>
#include <iosfwd>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/error_table.hpp"
#include "metrics/exact.hpp"
#include "run/record.hpp"
#include "scene/scene.hpp"

namespace wctgv::foam {
class CaseReader;
}

namespace wctgv::run {

// One of a solver's own run-time settings (OpenFOAM's MPI ranks, the particle solver's engine):
// `wctgv run-case` offers each runner's as the flag --NAME, a study passes them on, and each
// runner reads its own (Runner::setting), so no other layer knows which solver has which.
struct Setting {
  enum class Kind { Count, Choice, Switch };  // a positive whole number, one of `choices`, a flag
  std::string name;                           // the flag without its dashes
  Kind kind = Kind::Count;
  std::string value;  // the default ("false" for a switch)
  std::string help;
  std::vector<std::string> choices;
  // Empty where the setting takes `given`, else why not ("expected a positive whole number, got
  // '0'"): what a flag's or a spec's message says after its name.
  std::string refusal(const std::string& given) const;
};

// Every setting of the runners, each name once (runners share `threads`), in the table's order.
std::vector<Setting> allSettings();

// `threads`: a run's threads, the particle solver's OpenMP threads or an external command's
// {threads}, a setting of each runner that takes them; its default, 0, is OpenMP's (all cores).
Setting threadsSetting();

struct RunOptions {
  // What the run is measured against (its errors files: Runner::resultsDir(CASE, against)).
  metrics::Against against = metrics::Against::Analytic;
  // Runners' settings by name, as given; one a runner does not have is not its business, and one
  // it has but is not here takes its default.
  std::map<std::string, std::string> settings;
};

// Told about the progress of a solver that steps in this process, between its steps.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void step(double time, double endTime, long steps, long totalSteps) = 0;
};

struct MeasureOptions {
  std::string times = "all";  // which written times: 'all', 'latest', a list, ranges
  // The scene of the case from its path and its number of cells; empty: its system/wctgvDict,
  // or for a case without one the scene its files give (foam::sceneFromCaseFiles).
  std::function<Scene(const std::string& casePath, long meshCells)> scene;
  // How messages name a scene from `scene` for a case without system/wctgvDict.
  std::string sceneSource = "the flags";
  // The case check (foam/case_check.hpp) already done by the caller.
  bool caseChecked = false;
  // `wctgv errors`: with 'all' or 'latest', a case without a time after 0 is an InputError ("run
  // the solver first") rather than the errors of its initial state alone.
  bool requireRun = false;
  metrics::Against against = metrics::Against::Analytic;
};

// One case measured: each selected time against the analytic solution, the errors files written
// (unless every time failed). A time that cannot be measured is counted and the first failure
// kept, and the others still measured.
struct Measured {
  std::string path;
  Scene scene;
  std::vector<metrics::TimeErrors> times;
  // The centre pressure at every step, where the solver recorded one (centre.csv).
  std::optional<metrics::CentreHistory> history;
  int failures = 0;
  std::optional<ExitCode> firstCode;  // of the first failure
  std::string firstMessage;
  std::exception_ptr first;  // the first failure, as thrown

  // Counts a time that could not be measured, keeping the first; called in its catch block.
  void failed(const Error& e) {
    ++failures;
    if (firstCode) return;
    firstCode = e.code();
    firstMessage = e.what();
    first = std::current_exception();
  }
};

// The report's contour grid: the scene's N x N cell centres, with the exact p and omega there
// (dimensionless point values) at one time.
struct ContourGrid {
  int n = 0;
  std::vector<double> x, y, p, omega;
};

struct RunResult {
  Scene scene;
  RunRecord record;
  std::vector<metrics::TimeErrors> times;  // every time measured
};

class Runner {
 public:
  virtual ~Runner() = default;
  // How --solver, a spec's `solvers` and the job list name it: "openfoam", "sph", "spectral".
  virtual std::string name() const = 0;
  // The name its results carry (results.csv, summary.json): the scene's solver.
  virtual std::string solverName(const Scene& scene) const = 0;
  // CASE/postProcessing/<resultsName>: errors.csv, summary.json and the run record; measured
  // against the spectral reference, <resultsName>-spectral.
  virtual std::string resultsName() const = 0;
  std::string resultsDir(const std::string& casePath,
                         metrics::Against against = metrics::Against::Analytic) const {
    return casePath + "/postProcessing/" + metrics::resultsName(resultsName(), against);
  }
  // False for a wctgvDict key ("sph.delta", "format") the solver ignores: a study varying it
  // runs this solver once.
  virtual bool reads(const std::string& key) const = 0;
  // Empty when the scene says all the solver needs; else what is missing, one line ("external
  // .command: empty: ..."). A spec without `solvers` runs the configured ones; one naming an
  // unconfigured solver is refused at its `solvers` line.
  virtual std::string unconfigured(const Scene&) const { return ""; }
  // Its own settings, each a `wctgv run-case` flag.
  virtual std::vector<Setting> settings() const { return {}; }
  // The value of its setting `name` in `options`, else the default; UsageError "--NAME: expected
  // ..." for a value the setting does not take.
  std::string setting(const RunOptions& options, const std::string& name) const;
  // A Count setting's value as a number.
  int count(const RunOptions& options, const std::string& name) const {
    return std::stoi(setting(options, name));
  }
  // The cores a run takes (by default its `threads` where it has that setting, at least one; else
  // one) and its `wctgv run-case` flags (its settings given in `options` among them).
  virtual int slots(const RunOptions& options) const;
  virtual std::vector<std::string> flags(const RunOptions& options) const;
  // How far a running job has got (dimensionless time), from the case and the job's own log (the
  // run-case output); -1 when it cannot tell yet.
  virtual double reachedTime(const std::string& casePath, const std::string& jobLog) const;

  // What an earlier, unfinished run left, gone.
  virtual void clear(const std::string& casePath) const = 0;
  // Its errors files and record, against either solution: the part of clear() every runner has.
  void clearResults(const std::string& casePath) const {
    fs::remove_all(resultsDir(casePath));
    fs::remove_all(resultsDir(casePath, metrics::Against::Spectral));
  }
  // Runs the solver on the case's scene, measures every written time and writes the errors
  // files, with what it does on `log`. A solver that fails or blows up gives record.ok = false;
  // an interrupted one (SIGINT) throws Interrupted. Called by runCase alone, once it has checked
  // the case and cleared what an earlier run left.
  virtual RunResult run(const std::string& casePath, const RunOptions& options, Observer& observer,
                        std::ostream& log) const = 0;
  // Its p and omega on `grid` at time `t`, as the report's contours draw them: the exact point
  // value plus its own error where it has its unknowns. False when it wrote no fields of that
  // time, or has none to draw.
  virtual bool contourFields(const std::string& /*casePath*/, const Scene& /*scene*/, double /*t*/,
                             const ContourGrid& /*grid*/, std::vector<double>& /*p*/,
                             std::vector<double>& /*omega*/) const {
    return false;
  }
  // Measures what a run wrote, printing a line on `log`.
  virtual Measured measure(const std::string& casePath, const MeasureOptions& options,
                           std::ostream& log) const = 0;
};

// Every runner, in the order results list them.
const std::vector<const Runner*>& runners();
std::vector<std::string> runnerNames();
// UsageError "WHAT: expected openfoam, sph, spectral or external, got 'NAME'" for an unknown name.
const Runner& runner(const std::string& name, const std::string& what);

// The case check of foam/case_check.hpp: InputError on a contradiction with `scene`, each warning
// a line "wctgv: warning: ..." on `log`. `sceneSource` names where the scene came from.
void checkCase(const std::string& casePath, const Scene& scene, const std::string& sceneSource,
               bool fromDict, std::ostream& log);

// The start of every runner's measure(): the case's path and scene, MeasureOptions::scene's, else
// its wctgvDict's, else (`fromCaseFiles`: the mesh solver's) the one the case's files give (said
// on `log`), checked against the case unless the caller has. `reader`: the case's, where the
// runner has read it already; else it is read here if needed.
Measured measuredScene(const std::string& casePath, const MeasureOptions& options,
                       bool fromCaseFiles, const foam::CaseReader* reader, std::ostream& log);

// One run, the unit of a study: checks the case, clears, runs, writes the record last.
RunResult runCase(const Runner& runner, const std::string& casePath, const RunOptions& options,
                  Observer& observer, std::ostream& log);

// An observer that ignores the steps.
class Quiet : public Observer {
 public:
  void step(double, double, long, long) override {}
};

}  // namespace wctgv::run
