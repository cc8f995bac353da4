// The record of a finished run, RESULTS/run: written last, so its presence means the run is
// finished (a study skips it) and its absence that it must be made again.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "metrics/case_errors.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/exact.hpp"
#include "scene/scene.hpp"

namespace wctgv::run {

struct RunRecord {
  bool ok = true;       // false: the solver failed or blew up (a result, e.g. of a stability study)
  std::string message;  // the failure, one line
  double failedAt = std::nan("");          // dimensionless time of the failure, when known
  double reachedTime = std::nan("");       // the latest time measured
  double wallSeconds = 0, cpuSeconds = 0;  // of the solver alone, not of the measuring
  double acousticNoise = std::nan(""), acousticNoiseMeanFree = std::nan("");
};

// The latest time and the acoustic noise (with and without the mean) of a run's measured times,
// from its centre-pressure history at every step where it has one (then `exact` is what the
// history was measured against); none of them when there are no times.
void summarise(RunRecord& record, const Scene& scene, const std::vector<metrics::TimeErrors>& times,
               const metrics::CentreHistory* history = nullptr,
               const metrics::Exact* exact = nullptr);

// Under `resultsDir` (a runner's CASE/postProcessing/<name>), made if missing.
void writeRunRecord(const std::string& resultsDir, const RunRecord& record);
// nullopt when the run has not finished; InputError naming the file when it is malformed.
std::optional<RunRecord> readRunRecord(const std::string& resultsDir);

}  // namespace wctgv::run
