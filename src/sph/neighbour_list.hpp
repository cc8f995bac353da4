// A Verlet list on the periodic unit square in blocks: the particles are sorted by cell (fine
// cells, row-major) when the list is built, so the particles of a row of adjacent cells are
// contiguous in memory, and particle i's neighbours within the kernel radius plus a skin are a few
// contiguous index ranges, one or two per cell row that the disk of that radius around it meets.
// The pair kernels read each range with unit-stride vector loads instead of gathering every
// neighbour through its index; they evaluate the range's particles beyond the radius too (zero
// weight), about 1.5x the pairs of an index list, for no gathers. The list is reused over RK
// stages and steps until some particle has moved half the skin since (so no pair within the
// radius can be missing).
#pragma once

#include <cstdint>
#include <vector>

namespace wctgv::sph {

class NeighbourList {
 public:
  NeighbourList(double radius, double skin);

  // True on the first call or when a particle has moved skin/2 since the last build.
  bool due(const std::vector<double>& x, const std::vector<double>& y) const;
  // The cell-sorted order of particles at (x, y) in [0, 1]: slot k of the sorted arrays takes
  // particle order()[k]. Stable and serial, so the same bits whatever the thread count.
  const std::vector<std::int32_t>& sort(const std::vector<double>& x, const std::vector<double>& y);
  // Builds the ranges from positions in [0, 1], already in sort()'s order.
  void build(const std::vector<double>& x, const std::vector<double>& y);

  // Particle i's neighbours are the index ranges [ranges()[3 r], ranges()[3 r + 1]) for r in
  // [i stride(), i stride() + count()[i]); the particle itself is among them. Each range's
  // particles are seen at their periodic image x_j + (ox, oy), ranges()[3 r + 2] =
  // 3 (oy + 1) + ox + 1, from the positions at the build on, as long as the positions are not
  // wrapped into the square until the next build; unless images() is false (the kernel's disk
  // spans the square): then x_i - x_j is to the nearest image.
  const std::vector<std::int32_t>& count() const { return count_; }
  const std::vector<std::int32_t>& ranges() const { return ranges_; }
  int stride() const { return stride_; }
  bool images() const { return images_; }
  long builds() const { return builds_; }
  std::size_t bytes() const;  // what the list holds, for the benchmark's bytes per particle

 private:
  int cellOf(double x, double y) const;

  double reach_, skin_;  // radius + skin (with a margin for round-off), skin
  int nc_;               // cells per side
  int stride_;           // ranges per particle at most: two per cell row
  std::vector<std::int32_t> cellStart_, order_, cell_, count_, ranges_;
  std::vector<double> x0_, y0_;  // the positions at the last build
  long builds_ = 0;
  bool images_ = true;
};

}  // namespace wctgv::sph
