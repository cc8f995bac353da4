// Neighbour search on the periodic unit square: a cell-linked list (counting sort of particles
// into nc x nc cells no narrower than the kernel radius), so each particle's neighbours lie in
// the 3 x 3 block of cells around its own, wrapped around the torus.
#pragma once

#include <cstdint>
#include <vector>

namespace wctgv::sph {

class CellList {
 public:
  explicit CellList(double radius);

  void build(const std::vector<double>& x, const std::vector<double>& y);

  int cellsPerSide() const { return nc_; }
  int cellOf(double x, double y) const {
    int cx = static_cast<int>(x * nc_), cy = static_cast<int>(y * nc_);
    cx = cx < 0 ? 0 : (cx >= nc_ ? nc_ - 1 : cx);
    cy = cy < 0 ? 0 : (cy >= nc_ ? nc_ - 1 : cy);
    return cy * nc_ + cx;
  }
  // The particles of cell c are order()[start(c) .. start(c + 1)).
  const std::vector<std::int32_t>& order() const { return order_; }
  std::int32_t start(int c) const { return start_[static_cast<std::size_t>(c)]; }
  // The 9 cells around cell c (itself included), wrapped.
  void neighbourCells(int c, int out[9]) const;

 private:
  int nc_;
  std::vector<std::int32_t> start_, order_, cellOfParticle_,
      cursor_;  // reused: no allocation per build
};

// x_i - x_j on the unit torus (the nearest image).
inline double periodicDelta(double d) {
  if (d > 0.5) return d - 1.0;
  if (d < -0.5) return d + 1.0;
  return d;
}

}  // namespace wctgv::sph
