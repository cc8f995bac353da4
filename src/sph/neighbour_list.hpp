// A Verlet list on the periodic unit square in blocks: the particles are sorted by row (thin
// horizontal bands, about a third of the disk's radius high) and by x within a row when the list is
// built, so particle i's neighbours within the kernel radius plus a skin are a few contiguous
// index ranges, one or two per row that the disk of that radius around it meets, each holding
// just the row's particles within the disk's half-width over the row (found by a search on x).
// The pair kernels read each range with unit-stride vector loads instead of gathering every
// neighbour through its index; they evaluate the range's particles beyond the radius too (zero
// weight), and pad each range to whole vectors, for no gathers: the tighter the ranges, the fewer
// wasted lanes. The list is reused over RK stages and steps until some particle has moved half
// the skin since (so no pair within the radius can be missing).
#pragma once

#include <cstdint>
#include <vector>

namespace wctgv::sph {

class NeighbourList {
 public:
  NeighbourList(double radius, double skin);

  // True on the first call or when a particle has moved skin/2 since the last build.
  bool due(const std::vector<double>& x, const std::vector<double>& y) const;
  // The order of particles at (x, y) in [0, 1] by row, then x, then index: slot k of the sorted
  // arrays takes particle order()[k]. Serial, and a total order, so the same bits whatever the
  // thread count.
  const std::vector<std::int32_t>& sort(const std::vector<double>& x, const std::vector<double>& y);
  // Builds the ranges from the positions that sort() was given, in its order (the search
  // needs each row's x sorted).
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
  // Blocks of whole rows, particles [blocks()[b], blocks()[b + 1]): each at least the radius high,
  // so a particle's neighbours above it (to the radius, cyclically) lie in its block or the next,
  // and a count divisible by 4, so that a half-pair pass can take the even blocks at once, then
  // the odd ones, without two blocks adding into the same particle, in an order that does not
  // depend on the thread count; one block when the square is too small for two (or no images).
  const std::vector<std::int32_t>& blocks() const { return blocks_; }
  long builds() const { return builds_; }
  std::size_t bytes() const;  // what the list holds, for the benchmark's bytes per particle

 private:
  int rowOf(double y) const;

  double reach_, skin_;  // radius + skin (with a margin for round-off), skin
  int nr_;               // rows
  int stride_;           // ranges per particle at most: two per row (the periodic wrap)
  std::vector<std::int32_t> rowStart_, order_, row_, count_, ranges_, blocks_;
  std::vector<double> x0_, y0_;  // the positions at the last build
  long builds_ = 0;
  bool images_ = true;
};

}  // namespace wctgv::sph
