#include <ostream>

#include "core/error.hpp"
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
  std::string expected;
  const auto& table = runners();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (table[i]->name() == name) return *table[i];
    expected += (i == 0 ? "" : i + 1 == table.size() ? " or " : ", ") + table[i]->name();
  }
  throw UsageError(what + ": expected " + expected + ", got '" + name + "'");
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
  RunOptions checked = options;
  checked.caseChecked = true;
  RunResult r = runner.run(casePath, checked, observer, log);
  writeRunRecord(runner.resultsDir(casePath, options.against), r.record);
  return r;
}

}  // namespace wctgv::run
