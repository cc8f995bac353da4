// Another code as a runner: the scene's `external { ... }` block (scene/external_params.hpp)
// says how to start it. The runner exports the initial state into CASE/external/ (as
// `wctgv export` does), runs the command in the case with the placeholders filled in, and
// measures what it wrote into CASE/external/output/ as `wctgv errors --particles` does, so a
// study runs any code beside openfoam, sph and spectral.
#include <algorithm>
#include <cstdlib>
#include <ostream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "foam/scene_dict.hpp"
#include "particles/initial_state.hpp"
#include "particles/writers.hpp"
#include "run/particle_files.hpp"
#include "run/runner.hpp"
#include "run/stopwatch.hpp"

namespace wctgv::run {
namespace {

std::string examplesDir() {
  if (const char* dir = std::getenv("WCTGV_EXAMPLES_DIR"); dir && *dir) return dir;
  return WCTGV_EXAMPLES_DIR;
}

// An error in the case's external block, at the entry's line of wctgvDict.
[[noreturn]] void badEntry(const std::string& casePath, const std::string& key,
                           const std::string& what) {
  throw InputError(foam::sceneDictPath(casePath) + ": external." + key + ": " + what);
}

struct Paths {
  std::string dir, state, output, log;
};

Paths pathsOf(const std::string& casePath, const Scene& scene) {
  const std::string dir = fs::absolute(casePath + "/external").lexically_normal().string();
  return {dir, dir + "/initial." + scene.external.state, dir + "/output", dir + "/log"};
}

// external.command with its placeholders filled in (docs/external.md lists them).
std::string commandLine(const std::string& casePath, const Scene& scene, const Paths& p,
                        int threads) {
  const auto& s = scene.scales;
  const std::vector<std::pair<std::string, std::string>> values = {
      {"state", process::shellQuoted(p.state)},
      {"output", process::shellQuoted(p.output)},
      {"case", process::shellQuoted(fs::absolute(casePath).lexically_normal().string())},
      {"examples", process::shellQuoted(examplesDir())},
      {"cells", std::to_string(scene.cells)},
      {"mach", shortestText(s.mach)},
      {"reynolds", s.isInviscid() ? "inf" : shortestText(s.reynolds)},
      {"endTime", shortestText(scene.endTime)},
      {"writeInterval", shortestText(scene.writeInterval)},
      {"initialState", analytic::toString(scene.initialState)},
      {"hOverDx", shortestText(scene.sph.hOverDx)},
      {"threads", std::to_string(threads > 0 ? threads : 1)},
  };
  const std::string& t = scene.external.command;
  std::string out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '{') {
      out += t[i];
      continue;
    }
    const auto close = t.find('}', i);
    const std::string name = close == std::string::npos ? "" : t.substr(i + 1, close - i - 1);
    const auto it = std::find_if(values.begin(), values.end(),
                                 [&](const auto& v) { return v.first == name; });
    if (it == values.end()) {
      std::string known;
      for (const auto& v : values) known += (known.empty() ? "{" : ", {") + v.first + "}";
      badEntry(casePath, "command",
               "unknown placeholder '" + t.substr(i, close == std::string::npos ? 1 : close - i + 1) +
                   "'; expected one of " + known);
    }
    out += it->second;
    i = close;
  }
  return out;
}

ParticleFileOptions measureOptions(const std::string& casePath, const Scene& scene,
                                   metrics::Against against) {
  ParticleFileOptions m;
  try {
    m.format = particles::parseFormat(scene.external.format, "format");
  } catch (const UsageError& e) {
    badEntry(casePath, "format", e.what());
  }
  try {
    m.fields = particles::parseFieldMap(scene.external.fields, "fields");
  } catch (const UsageError& e) {
    badEntry(casePath, "fields", e.what());
  }
  m.dimensional = scene.external.dimensional;
  m.against = against;
  m.resultsName = "wctgv-external";
  m.solver = scene.external.label;
  return m;
}

class ExternalRunner : public Runner {
 public:
  std::string name() const override { return "external"; }
  std::string solverName(const Scene& scene) const override { return scene.external.label; }
  std::string resultsName() const override { return "wctgv-external"; }
  // The physics and its own block; not the other solvers' numerics.
  bool reads(const std::string& key) const override {
    return key.rfind("external.", 0) == 0 || physicsKey(key);
  }
  std::string unconfigured(const Scene& scene) const override {
    if (!scene.external.command.empty()) return "";
    return "external.command: empty: set it to the command that runs your code, e.g. \"python3 "
           "{examples}/pysph/wctgv_pysph.py --state {state} --output {output} ...\" "
           "(docs/external.md)";
  }
  std::vector<Setting> settings() const override { return {threadsSetting()}; }

  void clear(const std::string& casePath) const override {
    fs::remove_all(casePath + "/external");
    clearResults(casePath);
  }

  RunResult run(const std::string& casePath, const RunOptions& o, Observer& observer,
                std::ostream& log) const override {
    RunResult result{foam::readScene(casePath), {}, {}};
    const Scene& scene = result.scene;
    if (const std::string missing = unconfigured(scene); !missing.empty())
      throw InputError(foam::sceneDictPath(casePath) + ": " + missing);
    const ParticleFileOptions measuring = measureOptions(casePath, scene, o.against);
    const Paths p = pathsOf(casePath, scene);
    const std::string command = commandLine(casePath, scene, p, count(o, "threads"));
    fs::create_directories(p.output);
    particles::ExportOptions exported;
    exported.dimensional = scene.external.dimensional;
    particles::writeFrame(p.state, particles::parseFormat(scene.external.state, "state"),
                          particles::latticeState(scene, exported));

    log << "run-case: " << scene.external.label << ": " << command << ", log " << p.log
        << std::endl;
    RunRecord& r = result.record;
    observer.step(0, scene.endTime, 0, 0);
    const Stopwatch clock(RUSAGE_CHILDREN);
    const int status = process::run({"/bin/sh", "-c", command}, p.log, casePath);
    r.wallSeconds = clock.wall();
    r.cpuSeconds = clock.cpu();
    if (process::interrupted(status) || interruptSignal())
      throw Interrupted(casePath + ": " + scene.external.label + " interrupted");
    if (!process::succeeded(status)) {
      r.ok = false;
      r.message = scene.external.label + " " + process::describe(status) + " (log: " + p.log + ")";
    }
    // What it wrote is measured even after a failure: the times before a blow-up are results.
    try {
      result.times = measureParticleFiles(casePath, p.output, measuring, log).times;
    } catch (const Error& e) {
      if (r.ok) {
        r.ok = false;
        r.message = e.what();
      }
      log << "wctgv: error: " << e.what() << "\n";
    }
    summarise(r, scene, result.times);
    if (!r.ok) r.failedAt = r.reachedTime;
    observer.step(scene.endTime, scene.endTime, 1, 1);
    return result;
  }

  Measured measure(const std::string& casePath, const MeasureOptions& o,
                   std::ostream& log) const override {
    const Scene scene = measuredScene(casePath, o, false, nullptr, log).scene;
    return measureParticleFiles(casePath, pathsOf(casePath, scene).output,
                                measureOptions(casePath, scene, o.against), log);
  }
};

}  // namespace

const Runner& externalRunner() {
  static const ExternalRunner runner;
  return runner;
}

}  // namespace wctgv::run
