// One run of one solver on one case, the unit of a study (`wctgv run-case`): the solver runs,
// its written times are measured, and a run record is written last, so a record's presence
// means the run is finished (a study skips it) and its absence that it must be made again.
#pragma once

#include <cmath>
#include <iosfwd>
#include <optional>
#include <string>

#include "core/scene.hpp"

namespace wctgv::study {

enum class SolverKind { Openfoam, Sph };
const char* toString(SolverKind kind);  // "openfoam", "sph"
SolverKind parseSolverKind(const std::string& text, const std::string& what);
// The name results carry: the scene's OpenFOAM solver, or "sph".
std::string solverName(const Scene& scene, SolverKind kind);
// CASE/postProcessing/wctgv or .../wctgv-sph: errors.csv, summary.json and the run record.
std::string resultsDir(const std::string& casePath, SolverKind kind);

struct RunRecord {
  bool ok = true;       // false: the solver failed or blew up (a result, e.g. of a stability study)
  std::string message;  // the failure, one line
  double failedAt = std::nan("");          // dimensionless time of the failure, when known
  double reachedTime = std::nan("");       // the latest time measured
  double wallSeconds = 0, cpuSeconds = 0;  // of the solver alone, not of the measuring
  double acousticNoise = std::nan(""), acousticNoiseMeanFree = std::nan("");
};

void writeRunRecord(const std::string& casePath, SolverKind kind, const RunRecord& record);
// nullopt when the run has not finished; InputError naming the file when it is malformed.
std::optional<RunRecord> readRunRecord(const std::string& casePath, SolverKind kind);

struct RunOptions {
  int processes = 1;  // MPI ranks of an OpenFOAM run: decomposePar, then mpirun -np
  int threads = 1;    // OpenMP threads of an SPH run
};

// Clears what an earlier, unfinished run left, runs the solver (OpenFOAM's log in
// CASE/log.<solver>), measures every written time and writes the record. A solver that fails or
// blows up gives a record with ok = false; an interrupted one (SIGINT) throws and leaves none.
RunRecord runCase(const std::string& casePath, SolverKind kind, const RunOptions& options,
                  std::ostream& log);

}  // namespace wctgv::study
