#include "sph/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include "sph/cell_list.hpp"

namespace wctgv::sph {
namespace {

// Cells a side of the disk's radius: finer cells trim the ranges closer to the disk (fewer
// pairs beyond the radius) but cut them into more, shorter pieces; 4 measured fastest.
constexpr double cellsPerReach = 4.0;

int wrapIndex(int c, int n) {
  c %= n;
  return c < 0 ? c + n : c;
}

}  // namespace

NeighbourList::NeighbourList(double radius, double skin)
    : reach_((radius + skin) * (1.0 + 1e-9) + 1e-12), skin_(skin) {
  nc_ = std::max(1, static_cast<int>(std::floor(cellsPerReach / reach_)));
  const int rows = std::min(nc_, static_cast<int>(std::ceil(2.0 * reach_ * nc_)) + 1);
  stride_ = 2 * rows;
  cellStart_.assign(static_cast<std::size_t>(nc_) * nc_ + 1, 0);
}

std::size_t NeighbourList::bytes() const {
  return (cellStart_.capacity() + order_.capacity() + cell_.capacity() + count_.capacity() +
          ranges_.capacity()) *
             sizeof(std::int32_t) +
         (x0_.capacity() + y0_.capacity()) * sizeof(double);
}

int NeighbourList::cellOf(double x, double y) const {
  // Stage positions may lie just outside [0, 1): the cell is the wrapped position's.
  x -= std::floor(x);
  y -= std::floor(y);
  const int cx = std::min(nc_ - 1, static_cast<int>(x * nc_));
  const int cy = std::min(nc_ - 1, static_cast<int>(y * nc_));
  return cy * nc_ + cx;
}

bool NeighbourList::due(const std::vector<double>& x, const std::vector<double>& y) const {
  if (x0_.size() != x.size()) return true;
  const double limit = 0.25 * skin_ * skin_;  // (skin / 2)^2
  const auto n = static_cast<long>(x.size());
  long moved = 0;
#pragma omp parallel for schedule(static) reduction(+ : moved)
  for (long li = 0; li < n; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double dx = periodicDelta(x[i] - x0_[i]), dy = periodicDelta(y[i] - y0_[i]);
    moved += dx * dx + dy * dy > limit ? 1 : 0;
  }
  return moved > 0;
}

const std::vector<std::int32_t>& NeighbourList::sort(const std::vector<double>& x,
                                                     const std::vector<double>& y) {
  const std::size_t n = x.size();
  cell_.resize(n);
  order_.resize(n);
  std::fill(cellStart_.begin(), cellStart_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_[i] = cellOf(x[i], y[i]);
    ++cellStart_[static_cast<std::size_t>(cell_[i]) + 1];
  }
  for (std::size_t c = 1; c < cellStart_.size(); ++c) cellStart_[c] += cellStart_[c - 1];
  std::vector<std::int32_t> cursor(cellStart_.begin(), cellStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order_[static_cast<std::size_t>(cursor[static_cast<std::size_t>(cell_[i])]++)] =
        static_cast<std::int32_t>(i);
  return order_;
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  const auto stride = static_cast<std::size_t>(stride_);
  count_.assign(n, 0);
  ranges_.assign(2 * stride * n, 0);
  const double w = 1.0 / nc_, r2 = reach_ * reach_;
  const auto cells = static_cast<std::size_t>(nc_);
  const auto count = static_cast<long>(n);
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double xi = x[i] - std::floor(x[i]), yi = y[i] - std::floor(y[i]);
    int cy0 = static_cast<int>(std::floor((yi - reach_) * nc_));
    int cy1 = static_cast<int>(std::floor((yi + reach_) * nc_));
    const bool allRows = cy1 - cy0 + 1 >= nc_;
    if (allRows) {
      cy0 = 0;
      cy1 = nc_ - 1;
    }
    std::int32_t* out = &ranges_[2 * stride * i];
    int k = 0;
    auto add = [&](std::size_t row, int a, int b) {  // cells a..b of the row
      const std::int32_t begin = cellStart_[row * cells + static_cast<std::size_t>(a)];
      const std::int32_t end = cellStart_[row * cells + static_cast<std::size_t>(b) + 1];
      if (begin == end) return;
      out[2 * k] = begin;
      out[2 * k + 1] = end;
      ++k;
    };
    for (int c = cy0; c <= cy1; ++c) {
      const auto row = static_cast<std::size_t>(wrapIndex(c, nc_));
      // The disk's half-width over this row: its nearest y to the particle (an image when the
      // row wrapped).
      const double dy = allRows ? 0.0 : std::max({0.0, c * w - yi, yi - (c + 1) * w});
      const double ex = std::sqrt(std::max(0.0, r2 - dy * dy));
      const int cx0 = static_cast<int>(std::floor((xi - ex) * nc_));
      const int cx1 = static_cast<int>(std::floor((xi + ex) * nc_));
      if (cx1 - cx0 + 1 >= nc_) {
        add(row, 0, nc_ - 1);
        continue;
      }
      const int a = wrapIndex(cx0, nc_), b = wrapIndex(cx1, nc_);
      if (a <= b) {
        add(row, a, b);
      } else {
        add(row, 0, b);
        add(row, a, nc_ - 1);
      }
    }
    count_[i] = k;
  }
  x0_ = x;
  y0_ = y;
  ++builds_;
}

}  // namespace wctgv::sph
