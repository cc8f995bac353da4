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

  // Calls f(j, dx, dy, r2) for each particle j != i closer to particle i than sqrt(r2max), with
  // (dx, dy) = x_i - x_j on the torus. The list must have been built from x, y.
  template <class F>
  void forNeighbours(std::size_t i, const std::vector<double>& x, const std::vector<double>& y,
                     double r2max, F&& f) const;
  // The same about any point (px, py) of the unit square: every particle j closer than
  // sqrt(r2max), (dx, dy) = (px, py) - x_j.
  template <class F>
  void forNear(double px, double py, const std::vector<double>& x, const std::vector<double>& y,
               double r2max, F&& f) const;

  // Calls g(i) for every particle, cell by cell (neighbours stay in cache), cells in parallel.
  template <class G>
  void forEachParticle(G&& g) const;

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

template <class F>
void CellList::forNeighbours(std::size_t i, const std::vector<double>& x,
                             const std::vector<double>& y, double r2max, F&& f) const {
  int around[9];
  neighbourCells(cellOfParticle_[i], around);
  const double xi = x[i], yi = y[i];
  for (int k = 0; k < 9; ++k) {
    const auto c = static_cast<std::size_t>(around[k]);
    for (std::int32_t b = start_[c]; b < start_[c + 1]; ++b) {
      const auto j = static_cast<std::size_t>(order_[static_cast<std::size_t>(b)]);
      const double dx = periodicDelta(xi - x[j]), dy = periodicDelta(yi - y[j]);
      const double r2 = dx * dx + dy * dy;
      if (r2 < r2max && j != i) f(j, dx, dy, r2);
    }
  }
}

template <class F>
void CellList::forNear(double px, double py, const std::vector<double>& x,
                       const std::vector<double>& y, double r2max, F&& f) const {
  int around[9];
  neighbourCells(cellOf(px, py), around);
  for (int k = 0; k < 9; ++k) {
    const auto c = static_cast<std::size_t>(around[k]);
    for (std::int32_t b = start_[c]; b < start_[c + 1]; ++b) {
      const auto j = static_cast<std::size_t>(order_[static_cast<std::size_t>(b)]);
      const double dx = periodicDelta(px - x[j]), dy = periodicDelta(py - y[j]);
      const double r2 = dx * dx + dy * dy;
      if (r2 < r2max) f(j, dx, dy, r2);
    }
  }
}

template <class G>
void CellList::forEachParticle(G&& g) const {
  const int cells = nc_ * nc_;
#pragma omp parallel for schedule(dynamic, 4)
  for (int c = 0; c < cells; ++c)
    for (std::int32_t a = start_[static_cast<std::size_t>(c)];
         a < start_[static_cast<std::size_t>(c) + 1]; ++a)
      g(static_cast<std::size_t>(order_[static_cast<std::size_t>(a)]));
}

}  // namespace wctgv::sph
