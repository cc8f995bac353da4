// Observed order of convergence: the least-squares slope of log(error) against log(h), and the
// orders of one scene on several meshes, as `wctgv errors` prints them and a study's summary.json
// gives them.
#pragma once

#include <optional>
#include <vector>

#include "metrics/norm_table.hpp"

namespace wctgv::metrics {

// Fits log e = a + q log h over the points with e > 0 (at least two); q is the order. NaN when
// fewer than two usable points.
double observedOrder(const std::vector<double>& h, const std::vector<double>& error);

// One mesh's errors at the time the order is taken.
struct MeshErrors {
  int cells = 0;               // N of the N x N mesh: h = 1/N
  double time = 0;             // dimensionless
  std::vector<double> errors;  // one per norm, in the order the norms are given
};

// The first mesh whose time is not the first one's (core/time.hpp's sameTime): orders of
// different times mix the decay of the vortex into the slope.
std::optional<std::size_t> atAnotherTime(const std::vector<MeshErrors>& meshes);

struct NormOrder {
  const Column* norm;
  std::vector<double> errors;  // |error| of each mesh
  double order;                // NaN unless every error is a positive finite number
};

// Each norm's order over the meshes, which must be at one time (atAnotherTime: none).
std::vector<NormOrder> observedOrders(const std::vector<MeshErrors>& meshes,
                                      const std::vector<const Column*>& norms);

}  // namespace wctgv::metrics
