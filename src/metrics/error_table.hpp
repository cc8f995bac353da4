// The error metrics as files, OpenFOAM's convention for post-processing output:
// CASE/postProcessing/<name>/errors.csv (a row per time) and summary.json.
#pragma once

#include <string>
#include <vector>

#include "metrics/case_errors.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {

// The CSV's columns, in order, with each row's value; documented in docs/usage.md (`wctgv errors`).
std::vector<std::string> errorColumns();
std::vector<double> errorRow(const TimeErrors& t);

std::string errorsCsv(const std::vector<TimeErrors>& times);
std::string summaryJson(const std::string& casePath, const std::string& solver, const Scene& scene,
                        const std::vector<TimeErrors>& times, double acousticNoise);

// Writes both files atomically under CASE/postProcessing/<name>/.
void writeErrorFiles(const std::string& casePath, const std::string& name,
                     const std::string& solver, const Scene& scene,
                     const std::vector<TimeErrors>& times);

}  // namespace wctgv::metrics
