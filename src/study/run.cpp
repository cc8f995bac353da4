#include "study/run.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

#include "cli/errors.hpp"
#include "cli/sph.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "foam/case_reader.hpp"
#include "foam/dictionary.hpp"
#include "foam/format.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/case_errors.hpp"
#include "study/process.hpp"

namespace wctgv::study {
namespace {

std::string recordPath(const std::string& casePath, SolverKind kind) {
  return resultsDir(casePath, kind) + "/run";
}

std::string orNone(double v) {
  return std::isfinite(v) ? shortestText(v) : "none";
}

double cpuSeconds(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

class Stopwatch {
 public:
  explicit Stopwatch(int who) : who_(who), cpu0_(cpuSeconds(who)) {}
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double cpu() const { return cpuSeconds(who_) - cpu0_; }

 private:
  int who_;
  double cpu0_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// A log's last "Time = X" (OpenFOAM's line at each step): when a solver that died died.
double lastLoggedTime(const std::string& logPath) {
  std::ifstream in(logPath);
  std::string line;
  double t = std::nan("");
  while (std::getline(in, line))
    if (line.rfind("Time = ", 0) == 0) t = std::strtod(line.c_str() + 7, nullptr);
  return t;
}

// What an unfinished run left behind goes, so a rerun starts clean: written times but 0,
// processor directories, the results.
void clearOpenfoamRun(const std::string& casePath) {
  for (const auto& t : foam::listTimes(casePath))
    if (t.value != 0.0) fs::remove_all(casePath + "/" + t.name);
  for (const auto& e : fs::directory_iterator(casePath))
    if (e.path().filename().string().rfind("processor", 0) == 0) fs::remove_all(e.path());
  fs::remove_all(resultsDir(casePath, SolverKind::Openfoam));
}

void writeDecomposeParDict(const std::string& casePath, int processes) {
  // The mesh is one cell deep: split along x only.
  const std::string text = foam::header("dictionary", "system", "decomposeParDict", "ascii", "") +
                           "numberOfSubdomains " + std::to_string(processes) +
                           ";\nmethod simple;\nsimpleCoeffs\n{\n    n (" +
                           std::to_string(processes) + " 1 1);\n    delta 0.001;\n}\n";
  writeFileAtomic(casePath + "/system/decomposeParDict", text);
}

RunRecord runOpenfoam(const std::string& casePath, const Scene& scene, const RunOptions& o,
                      std::ostream& log) {
  clearOpenfoamRun(casePath);
  // Debian's OpenFOAM binaries find their etc/ through it.
  setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
  const std::string solver = toString(scene.solver);
  std::vector<std::string> argv = {solver};
  if (o.processes > 1) {
    writeDecomposeParDict(casePath, o.processes);
    const int status = run({"decomposePar", "-force"}, casePath + "/log.decomposePar", casePath);
    if (interrupted(status)) throw Interrupted(casePath + ": decomposePar interrupted");
    if (!succeeded(status))
      throw ExternalError(casePath + ": decomposePar " + describe(status) + " (log: " + casePath +
                          "/log.decomposePar)");
    argv = {"mpirun", "-np", std::to_string(o.processes), "-x", "WM_PROJECT_DIR"};
    if (geteuid() == 0) argv.insert(argv.begin() + 1, "--allow-run-as-root");
    argv.insert(argv.begin() + 1, "--oversubscribe");
    argv.push_back(solver);
    argv.push_back("-parallel");
  }
  const std::string logPath = casePath + "/log." + solver;
  log << "run-case: " << solver
      << (o.processes > 1 ? " on " + std::to_string(o.processes) + " ranks" : "") << ", log "
      << logPath << std::endl;
  RunRecord r;
  const Stopwatch clock(RUSAGE_CHILDREN);
  const int status = run(argv, logPath, casePath);
  r.wallSeconds = clock.wall();
  r.cpuSeconds = clock.cpu();
  // No record: the run is made again, from a clean state, when the study resumes.
  if (interrupted(status) || interruptSignal())
    throw Interrupted(casePath + ": " + solver + " interrupted");
  if (!succeeded(status)) {
    r.ok = false;
    r.message = solver + " " + describe(status) + " (log: " + logPath + ")";
    r.failedAt = scene.scales.fromTime(lastLoggedTime(logPath));
  }

  const auto measured = cli::measureCase(cli::ErrorsOptions{}, casePath, log);
  if (measured.failures > 0) log << "wctgv: error: " << measured.firstMessage << "\n";
  if (measured.failures > 0 && r.ok) {
    // A solver that ends well but wrote NaN has blown up too; any other failure is the reader's.
    if (measured.firstCode != ExitCode::Numerical) std::rethrow_exception(measured.first);
    r.ok = false;
    r.message = measured.firstMessage;
  }
  if (!measured.times.empty()) {
    r.reachedTime = measured.times.back().time;
    r.acousticNoise = metrics::acousticNoise(measured.scene, measured.times);
    r.acousticNoiseMeanFree = metrics::acousticNoise(measured.scene, measured.times, true);
  }
  if (!r.ok && !std::isfinite(r.failedAt)) r.failedAt = r.reachedTime;
  return r;
}

RunRecord runSph(const std::string& casePath, const RunOptions& o, std::ostream& log) {
  fs::remove_all(casePath + "/sph");
  fs::remove_all(resultsDir(casePath, SolverKind::Sph));
  const Scene scene = foam::readScene(casePath);
  cli::SphOptions so;
  so.casePath = casePath;
  so.threads = o.threads;
  std::vector<metrics::TimeErrors> times;
  RunRecord r;
  const Stopwatch clock(RUSAGE_SELF);
  try {
    cli::runSph(so, log, log, &times);
  } catch (const NumericalError& e) {
    r.ok = false;
    r.message = e.what();
    r.failedAt = e.time();
  }
  r.wallSeconds = clock.wall();
  r.cpuSeconds = clock.cpu();
  if (!times.empty()) {
    r.reachedTime = times.back().time;
    r.acousticNoise = metrics::acousticNoise(scene, times);
    r.acousticNoiseMeanFree = metrics::acousticNoise(scene, times, true);
  }
  return r;
}

}  // namespace

const char* toString(SolverKind kind) {
  return kind == SolverKind::Sph ? "sph" : "openfoam";
}

SolverKind parseSolverKind(const std::string& text, const std::string& what) {
  if (text == "openfoam") return SolverKind::Openfoam;
  if (text == "sph") return SolverKind::Sph;
  throw UsageError(what + ": expected openfoam or sph, got '" + text + "'");
}

std::string solverName(const Scene& scene, SolverKind kind) {
  return kind == SolverKind::Sph ? "sph" : toString(scene.solver);
}

std::string resultsDir(const std::string& casePath, SolverKind kind) {
  return casePath +
         (kind == SolverKind::Sph ? "/postProcessing/wctgv-sph" : "/postProcessing/wctgv");
}

void writeRunRecord(const std::string& casePath, SolverKind kind, const RunRecord& r) {
  std::string message = r.message;
  for (char& c : message)
    if (c == '"' || c == '\n') c = '\'';
  const std::string text =
      foam::header("dictionary", "postProcessing", "run", "ascii",
                   "The record of a finished run (wctgv run-case); times dimensionless") +
      "status          " + (r.ok ? "ok" : "failed") + ";\nmessage         \"" + message +
      "\";\nfailedAt        " + orNone(r.failedAt) + ";\nreachedTime     " + orNone(r.reachedTime) +
      ";\nwallSeconds     " + shortestText(r.wallSeconds) + ";\ncpuSeconds      " +
      shortestText(r.cpuSeconds) + ";\nacousticNoise   " + orNone(r.acousticNoise) +
      ";\nacousticNoiseMeanFree " + orNone(r.acousticNoiseMeanFree) + ";\n";
  fs::create_directories(resultsDir(casePath, kind));
  writeFileAtomic(recordPath(casePath, kind), text);
}

std::optional<RunRecord> readRunRecord(const std::string& casePath, SolverKind kind) {
  const std::string path = recordPath(casePath, kind);
  if (!fs::exists(path)) return std::nullopt;
  const auto d = foam::Dictionary::read(path);
  d.rejectUnknown({"FoamFile", "status", "message", "failedAt", "reachedTime", "wallSeconds",
                   "cpuSeconds", "acousticNoise", "acousticNoiseMeanFree"});
  auto optional = [&d](const char* key) {
    return d.word(key) == "none" ? std::nan("") : d.scalar(key);
  };
  RunRecord r;
  const std::string status = d.word("status");
  if (status != "ok" && status != "failed")
    throw InputError(foam::where(d, d.require("status")) + "expected ok or failed, got '" + status +
                     "'");
  r.ok = status == "ok";
  r.message = d.word("message");
  r.failedAt = optional("failedAt");
  r.reachedTime = optional("reachedTime");
  r.wallSeconds = d.scalar("wallSeconds");
  r.cpuSeconds = d.scalar("cpuSeconds");
  r.acousticNoise = optional("acousticNoise");
  r.acousticNoiseMeanFree = optional("acousticNoiseMeanFree");
  return r;
}

RunRecord runCase(const std::string& casePath, SolverKind kind, const RunOptions& options,
                  std::ostream& log) {
  const Scene scene = foam::readScene(casePath);
  const RunRecord r = kind == SolverKind::Sph ? runSph(casePath, options, log)
                                              : runOpenfoam(casePath, scene, options, log);
  writeRunRecord(casePath, kind, r);
  return r;
}

}  // namespace wctgv::study
