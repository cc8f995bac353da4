#include <algorithm>
#include <cassert>
#include <optional>
#include <ostream>

#include "core/error.hpp"
#include "core/text.hpp"
#include "foam/case_check.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_scene.hpp"
#include "foam/scene_dict.hpp"
#include "run/runner.hpp"

namespace wctgv::run {

// Each defined in its own file, run/<name>_runner.cpp.
const Runner& openfoamRunner();
const Runner& sphRunner();
const Runner& spectralRunner();
const Runner& externalRunner();

const std::vector<const Runner*>& runners() {
  static const std::vector<const Runner*> table = {&openfoamRunner(), &sphRunner(),
                                                   &spectralRunner(), &externalRunner()};
  return table;
}

std::vector<std::string> runnerNames() {
  std::vector<std::string> names;
  for (const Runner* r : runners()) names.push_back(r->name());
  return names;
}

const Runner& runner(const std::string& name, const std::string& what) {
  for (const Runner* r : runners())
    if (r->name() == name) return *r;
  throw UsageError(what + ": expected " + alternatives(runnerNames()) + ", got '" + name + "'");
}

Setting threadsSetting() {
  return {"threads",
          Setting::Kind::Count,
          "0",
          "threads of a run: the particle solver's OpenMP threads, an external command's "
          "{threads}; unset (0), OpenMP's default (all cores), and {threads} 1",
          {}};
}

std::string Setting::refusal(const std::string& v) const {
  switch (kind) {
    case Kind::Count: {
      std::size_t used = 0;
      long n = 0;
      try {
        n = std::stol(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || used == 0 || n < 1)
        return "expected a positive whole number, got '" + v + "'";
      return "";
    }
    case Kind::Switch:
      return v == "true" || v == "false" ? "" : "expected true or false, got '" + v + "'";
    case Kind::Choice:
      break;
  }
  if (std::find(choices.begin(), choices.end(), v) == choices.end())
    return "expected " + alternatives(choices) + ", got '" + v + "'";
  return "";
}

std::vector<Setting> allSettings() {
  std::vector<Setting> all;
  for (const Runner* r : runners())
    for (const Setting& s : r->settings())
      if (std::none_of(all.begin(), all.end(), [&](const Setting& a) { return a.name == s.name; }))
        all.push_back(s);
  return all;
}

std::string Runner::setting(const RunOptions& options, const std::string& name) const {
  const auto all = settings();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Setting& s) { return s.name == name; });
  assert(it != all.end() && "a runner reads only its own settings");
  const auto given = options.settings.find(name);
  if (given == options.settings.end()) return it->value;
  if (const std::string why = it->refusal(given->second); !why.empty())
    throw UsageError("--" + name + ": " + why);
  return given->second;
}

int Runner::slots(const RunOptions& options) const {
  const auto own = settings();
  const bool threaded =
      std::any_of(own.begin(), own.end(), [](const Setting& s) { return s.name == "threads"; });
  return threaded ? std::max(1, count(options, "threads")) : 1;
}

std::vector<std::string> Runner::flags(const RunOptions& options) const {
  std::vector<std::string> f;
  for (const Setting& s : settings())
    if (options.settings.count(s.name)) {
      const std::string v = setting(options, s.name);
      if (s.kind != Setting::Kind::Switch) {
        f.push_back("--" + s.name);
        f.push_back(v);
      } else if (v == "true") {
        f.push_back("--" + s.name);
      }
    }
  return f;
}

double Runner::reachedTime(const std::string&, const std::string& jobLog) const {
  // An in-process solver's progress, as run-case's progress log prints it.
  return lastNumberAfter(jobLog, "progress t = ").value_or(-1);
}

void checkCase(const std::string& casePath, const Scene& scene, const std::string& sceneSource,
               bool fromDict, std::ostream& log) {
  const foam::CaseReader reader(casePath);
  for (const auto& w : foam::checkCase(reader, scene, {sceneSource, fromDict}))
    log << "wctgv: warning: " << w << "\n";
}

Measured measuredScene(const std::string& path, const MeasureOptions& o, bool fromCaseFiles,
                       const foam::CaseReader* reader, std::ostream& log) {
  Measured r;
  r.path = path;
  std::optional<foam::CaseReader> own;  // read once, where needed and not given
  auto caseFiles = [&]() -> const foam::CaseReader& {
    if (!reader && !own) own.emplace(path);
    return reader ? *reader : *own;
  };
  std::error_code ec;
  const bool fromDict = fs::exists(foam::sceneDictPath(path), ec);
  std::string source = foam::sceneDictPath(path);
  if (o.scene) {
    r.scene = o.scene(path, caseFiles().mesh().cells);
    if (!fromDict) source = o.sceneSource;
  } else if (fromDict || !fromCaseFiles) {
    r.scene = foam::readScene(path);  // without a wctgvDict, the error that says so
  } else {
    r.scene = foam::sceneFromCaseFiles(caseFiles());
    source = "the case files";
  }
  if (!fromDict)
    log << path << ": no system/wctgvDict: the scene is from " << source << ": "
        << toString(r.scene.solver) << ", " << r.scene.cells << "x" << r.scene.cells << ", L "
        << formatNumber(r.scene.scales.length) << ", U0 " << formatNumber(r.scene.scales.velocity)
        << ", Ma " << formatNumber(r.scene.scales.mach) << ", Re "
        << formatNumber(r.scene.scales.reynolds) << ", " << analytic::toString(r.scene.initialState)
        << " state, cellValue " << toString(r.scene.cellValue) << "\n";
  if (!o.caseChecked)
    for (const auto& w : foam::checkCase(caseFiles(), r.scene, {source, fromDict}))
      log << "wctgv: warning: " << w << "\n";
  return r;
}

RunResult runCase(const Runner& runner, const std::string& casePath, const RunOptions& options,
                  Observer& observer, std::ostream& log) {
  // A bad scene, or a case that contradicts it, fails before anything is cleared.
  checkCase(casePath, foam::readScene(casePath), foam::sceneDictPath(casePath), true, log);
  runner.clear(casePath);
  RunResult r = runner.run(casePath, options, observer, log);
  writeRunRecord(runner.resultsDir(casePath, options.against), r.record);
  return r;
}

}  // namespace wctgv::run
