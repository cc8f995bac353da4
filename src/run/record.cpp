#include "run/record.hpp"

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "foam/dictionary.hpp"
#include "foam/format.hpp"

namespace wctgv::run {
namespace {

std::string recordPath(const std::string& resultsDir) {
  return resultsDir + "/run";
}

std::string orNone(double v) {
  return std::isfinite(v) ? shortestText(v) : "none";
}

}  // namespace

void summarise(RunRecord& record, const Scene& scene, const std::vector<metrics::TimeErrors>& times,
               const metrics::CentreHistory* history, const metrics::Exact* exact) {
  if (times.empty()) return;
  record.reachedTime = times.back().time;
  if (history && exact) {
    record.acousticNoise = metrics::historyNoise(scene, *exact, *history);
    record.acousticNoiseMeanFree = metrics::historyNoise(scene, *exact, *history, true);
    return;
  }
  record.acousticNoise = metrics::acousticNoise(scene, times);
  record.acousticNoiseMeanFree = metrics::acousticNoise(scene, times, true);
}

void writeRunRecord(const std::string& resultsDir, const RunRecord& r) {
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
  fs::create_directories(resultsDir);
  writeFileAtomic(recordPath(resultsDir), text);
}

std::optional<RunRecord> readRunRecord(const std::string& resultsDir) {
  const std::string path = recordPath(resultsDir);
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

}  // namespace wctgv::run
