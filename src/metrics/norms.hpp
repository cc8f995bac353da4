// Volume-weighted error norms of a cell field against its exact values.
#pragma once

#include <cstddef>
#include <vector>

namespace wctgv::metrics {

struct Norms {
  double l1 = 0, l2 = 0, linf = 0;  // absolute: sum |e| V / sum V, sqrt(sum e^2 V / sum V), max
  double l1Rel = 0, l2Rel = 0, linfRel = 0;  // each divided by the same norm of the exact field
};

// `components` values per cell; for vectors |e| is the Euclidean magnitude of the error vector.
// `volumes` one per cell.
Norms errorNorms(const std::vector<double>& numeric, const std::vector<double>& exact,
                 const std::vector<double>& volumes, int components);

}  // namespace wctgv::metrics
