// The error metrics as files, OpenFOAM's convention for post-processing output:
// CASE/postProcessing/<name>/errors.csv (a row per time) and summary.json.
#pragma once

#include <string>
#include <vector>

#include "metrics/case_errors.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/exact.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {

// The CSV's columns, in order, with each row's value; documented in docs/usage.md (`wctgv errors`).
std::vector<std::string> errorColumns();
std::vector<double> errorRow(const TimeErrors& t);

std::string errorsCsv(const std::vector<TimeErrors>& times);
// The acoustic noise, total and mean-free (acousticNoise, acousticNoiseMeanFree), is the time-RMS
// of `history` when there is one (acousticNoiseFrom "history", with its centreSpectrum), else of
// the written times (acousticNoiseFrom "writes"); the written times' are acousticNoiseSampled and
// acousticNoiseSampledMeanFree either way.
std::string summaryJson(const std::string& casePath, const std::string& solver, const Scene& scene,
                        const std::vector<TimeErrors>& times, const Exact& exact,
                        const CentreHistory* history = nullptr);

// An errors.csv read back: its header and its rows of numbers ("nan" included).
struct ErrorTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  // Row `row`'s value in `column`; NaN when the table has no such column.
  double at(std::size_t row, const std::string& column) const;
  double latest(const std::string& column) const { return at(rows.size() - 1, column); }
};

// The file as errorsCsv wrote it, whichever version's columns; an empty table when there is no
// file. InputError naming the file and line for a row of another length than the header or a
// value that is not a number.
ErrorTable readErrorTable(const std::string& csvPath);

// The times (dimensionless) of the rows of an errors.csv written before, so that a measurement of
// some times keeps the others; empty when there is none, or when its header is not this
// version's (those times are then not kept).
std::vector<double> measuredTimes(const std::string& csvPath);

// The results directory's name: <name> against the analytic solution, <name>-spectral against the
// spectral reference, so that the two measurements of one run stand side by side.
std::string resultsName(const std::string& name, Against against);

// Writes both files atomically under CASE/postProcessing/resultsName(name, exact)/, with
// centre.csv when there is a history (an earlier centre.csv removed when there is none), and
// returns that directory.
std::string writeErrorFiles(const std::string& casePath, const std::string& name,
                            const std::string& solver, const Scene& scene,
                            const std::vector<TimeErrors>& times, const Exact& exact,
                            const CentreHistory* history = nullptr);

}  // namespace wctgv::metrics
