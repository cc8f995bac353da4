// Observed order of convergence: the least-squares slope of log(error) against log(h).
#pragma once

#include <vector>

namespace wctgv::metrics {

// Fits log e = a + q log h over the points with e > 0 (at least two); q is the order. NaN when
// fewer than two usable points.
double observedOrder(const std::vector<double>& h, const std::vector<double>& error);

}  // namespace wctgv::metrics
