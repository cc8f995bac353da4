// The exact solution a run is measured against. The spectral reference (reference/) is computed
// once per solution and cached in the case, CASE/postProcessing/wctgv-reference/, with the
// parameters it belongs to: a later measurement of the same scene at the same times reads it back
// instead of solving again, and any change (Mach, Reynolds, form, state, times) solves again.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "metrics/exact.hpp"

namespace wctgv::run {

// Above this self-check (a bound of max |u|, |p| error) the reference says it is not converged:
// two orders below the smallest errors the solvers here reach.
constexpr double kReferenceTolerance = 1e-6;

// `times` dimensionless, ascending. For the spectral reference `casePath` holds the cache and
// `log` gets one line on what was computed or reused (and a warning above the tolerance when the
// self-check is made).
std::unique_ptr<metrics::Exact> exactSolution(metrics::Against against,
                                              const analytic::Parameters& parameters,
                                              const std::vector<double>& times,
                                              const std::string& casePath, std::ostream& log,
                                              const reference::Options& options = {},
                                              bool check = true);

// The cache file of one solution under CASE (by viscous form, initial state and modes; one
// solved without the self-check, the spectral runner's own, in a file of its own, so that at the
// reference's modes the two do not take each other's place).
std::string referenceCachePath(const std::string& casePath, const analytic::Parameters& parameters,
                               int modes = reference::Options{}.modes, bool check = true);

}  // namespace wctgv::run
