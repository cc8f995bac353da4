// The error metrics as files, OpenFOAM's convention for post-processing output:
// CASE/postProcessing/<name>/errors.csv (a row per time) and summary.json.
#pragma once

#include <string>
#include <vector>

#include "metrics/case_errors.hpp"
#include "metrics/exact.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {

// The CSV's columns, in order, with each row's value; documented in docs/usage.md (`wctgv errors`).
std::vector<std::string> errorColumns();
std::vector<double> errorRow(const TimeErrors& t);

std::string errorsCsv(const std::vector<TimeErrors>& times);
std::string summaryJson(const std::string& casePath, const std::string& solver, const Scene& scene,
                        const std::vector<TimeErrors>& times, double acousticNoise,
                        const Exact& exact);

// The times (dimensionless) of the rows of an errors.csv written before, so that a measurement of
// some times keeps the others; empty when there is none, or when its header is not this
// version's (those times are then not kept).
std::vector<double> measuredTimes(const std::string& csvPath);

// The results directory's name: <name> against the analytic solution, <name>-spectral against the
// spectral reference, so that the two measurements of one run stand side by side.
std::string resultsName(const std::string& name, Against against);

// Writes both files atomically under CASE/postProcessing/resultsName(name, exact)/ and returns
// that directory.
std::string writeErrorFiles(const std::string& casePath, const std::string& name,
                            const std::string& solver, const Scene& scene,
                            const std::vector<TimeErrors>& times, const Exact& exact);

}  // namespace wctgv::metrics
