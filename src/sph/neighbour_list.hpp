// A Verlet list on the periodic unit square: every particle's neighbours within the kernel
// radius plus a skin, found once through the cell list and reused over RK stages and steps until
// some particle has moved half the skin since (so no pair within the radius can be missing).
// The pair kernels then read j from one contiguous array per particle instead of walking nine
// cells, and test r < radius themselves.
#pragma once

#include <cstdint>
#include <vector>

#include "sph/cell_list.hpp"

namespace wctgv::sph {

class NeighbourList {
 public:
  NeighbourList(double radius, double skin);

  // Rebuilds when needed (first call, or a particle moved skin/2 since the last build); true if
  // it did.
  bool update(const std::vector<double>& x, const std::vector<double>& y);

  // Particle i's neighbours are index()[start()[i] .. start()[i + 1]).
  const std::vector<std::int32_t>& start() const { return start_; }
  const std::vector<std::int32_t>& index() const { return index_; }
  long builds() const { return builds_; }
  std::size_t bytes() const;  // what the list holds, for the benchmark's bytes per particle

 private:
  void build(const std::vector<double>& x, const std::vector<double>& y);

  double radius_, skin_;
  CellList cells_;
  std::vector<std::int32_t> start_, index_, count_;
  std::vector<double> x0_, y0_;  // the positions at the last build
  long builds_ = 0;
};

}  // namespace wctgv::sph
