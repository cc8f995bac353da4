// `wctgv errors CASE`: each written time of an OpenFOAM case against the analytic WC-TGV (or the
// spectral reference), its scene from system/wctgvDict, the scene flags, or the case's files.
#include <cmath>
#include <filesystem>
#include <ostream>

#include "cli/common.hpp"
#include "cli/errors_modes.hpp"
#include "foam/scene_dict.hpp"
#include "scene/scene.hpp"

namespace wctgv::cli::errors {
namespace {

Scene sceneOf(const ErrorsOptions& o, const std::string& casePath, long meshCells) {
  const std::string dict = foam::sceneDictPath(casePath);
  if (std::filesystem::exists(dict)) {
    if (sceneFlagsGiven(o))
      throw UsageError(dict +
                       " holds the scene of this case; scene flags (--mach, ...) are only "
                       "for a case without it");
    return foam::readScene(casePath);
  }
  if (o.mach.empty() || o.reynolds.empty())
    throw UsageError(casePath +
                     ": no system/wctgvDict; scene flags need --mach and --reynolds (and "
                     "--viscous, --init, --length, ... where not the default); without any the "
                     "scene is taken from the case files");
  Scene s;
  s.scales.length = o.length;
  s.scales.velocity = o.velocity;
  s.scales.density = o.density;
  s.scales.pRef = o.pRef;
  s.scales.mach = parseNumber(o.mach, "--mach");
  s.scales.reynolds = parseReynolds(o.reynolds);
  if (!o.viscous.empty()) setChoice(s, "viscousForm", o.viscous, "--viscous");
  if (!o.init.empty()) setChoice(s, "initialState", o.init, "--init");
  // Without the scene we cannot know how cells were initialised: compare with centre values.
  setChoice(s, "cellValue", o.cellValue.empty() ? "centre" : o.cellValue, "--cell-value");
  s.cells = static_cast<int>(std::lround(std::sqrt(static_cast<double>(meshCells))));
  s.validate();
  return s;
}

}  // namespace

CaseSet checkCases(const ErrorsOptions& o) {
  const metrics::Against against = metrics::parseAgainst(o.against, "--against");
  for (const std::string& path : o.cases) {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) throw IoError(path + ": no such case directory");
  }
  return {against, run::runner("openfoam", "errors")};
}

Measurements measureCases(const ErrorsOptions& o, const CaseSet& set, std::ostream& out) {
  run::MeasureOptions mo;
  mo.times = o.time;
  mo.against = set.against;
  mo.requireRun = true;
  mo.sceneSource = "the flags --mach, --reynolds, ...";
  // Without flags: each case's wctgvDict, or the scene its files give.
  if (sceneFlagsGiven(o))
    mo.scene = [&o](const std::string& path, long cells) { return sceneOf(o, path, cells); };
  Measurements m;
  for (const std::string& path : o.cases) {
    m.cases.push_back(set.openfoam.measure(path, mo, out));
    const run::Measured& r = m.cases.back();
    out << metrics::timesTable(r.times);
    m.failures += r.failures;
    if (!m.firstCode && r.firstCode) {
      m.firstCode = r.firstCode;
      m.firstMessage = r.firstMessage;
      m.first = r.first;
    }
  }
  return m;
}

void throwFailures(const Measurements& m) {
  if (m.failures == 1) std::rethrow_exception(m.first);
  if (m.failures > 1)
    throw Error(*m.firstCode, m.firstMessage + "; " + std::to_string(m.failures - 1) +
                                  " more time(s) could not be measured");
}

void runOneCase(const ErrorsOptions& o, std::ostream& out) {
  throwFailures(measureCases(o, checkCases(o), out));
}

}  // namespace wctgv::cli::errors
