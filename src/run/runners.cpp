#include <algorithm>
#include <cassert>
#include <ostream>

#include "core/error.hpp"
#include "core/text.hpp"
#include "foam/case_check.hpp"
#include "foam/case_reader.hpp"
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

std::string Runner::setting(const RunOptions& options, const std::string& name) const {
  const auto all = settings();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Setting& s) { return s.name == name; });
  assert(it != all.end() && "a runner reads only its own settings");
  const auto given = options.settings.find(name);
  if (given == options.settings.end()) return it->value;
  const std::string& v = given->second;
  const std::string flag = "--" + name;
  switch (it->kind) {
    case Setting::Kind::Count: {
      std::size_t used = 0;
      long n = 0;
      try {
        n = std::stol(v, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != v.size() || used == 0 || n < 1)
        throw UsageError(flag + ": expected a positive whole number, got '" + v + "'");
      return v;
    }
    case Setting::Kind::Switch:
      if (v != "true" && v != "false")
        throw UsageError(flag + ": expected true or false, got '" + v + "'");
      return v;
    case Setting::Kind::Choice:
      break;
  }
  if (std::find(it->choices.begin(), it->choices.end(), v) == it->choices.end())
    throw UsageError(flag + ": expected " + alternatives(it->choices) + ", got '" + v + "'");
  return v;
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
