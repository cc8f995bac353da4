#include "sph/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include "sph/cell_list.hpp"

namespace wctgv::sph {
namespace {

// Cells a side of the disk's radius: finer cells trim the ranges closer to the disk (fewer
// pairs beyond the radius) but cut them into more, shorter pieces; 4 measured fastest.
constexpr double cellsPerReach = 4.0;

// The period that cell c (unwrapped, any integer) lies in: floor(c / n).
int periodOf(int c, int n) {
  return c >= 0 ? c / n : -((n - 1 - c) / n);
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
  const int cx = std::max(0, std::min(nc_ - 1, static_cast<int>(x * nc_)));
  const int cy = std::max(0, std::min(nc_ - 1, static_cast<int>(y * nc_)));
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
  ranges_.assign(3 * stride * n, 0);
  const double w = 1.0 / nc_, r2 = reach_ * reach_;
  const auto cells = static_cast<std::size_t>(nc_);
  const auto count = static_cast<long>(n);
  long nearest = 0;
#pragma omp parallel for schedule(static) reduction(+ : nearest)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double xi = x[i], yi = y[i];
    int cy0 = static_cast<int>(std::floor((yi - reach_) * nc_));
    int cy1 = static_cast<int>(std::floor((yi + reach_) * nc_));
    const bool allRows = cy1 - cy0 + 1 >= nc_;
    if (allRows) {
      cy0 = 0;
      cy1 = nc_ - 1;
    }
    std::int32_t* out = &ranges_[3 * stride * i];
    int k = 0;
    bool images = !allRows;
    // Cells a..b of the row, whose particles are seen at x_j + (ox, oy).
    auto add = [&](std::size_t row, int a, int b, int ox, int oy) {
      const std::int32_t begin = cellStart_[row * cells + static_cast<std::size_t>(a)];
      const std::int32_t end = cellStart_[row * cells + static_cast<std::size_t>(b) + 1];
      if (begin == end) return;
      out[3 * k] = begin;
      out[3 * k + 1] = end;
      out[3 * k + 2] = 3 * (oy + 1) + ox + 1;
      ++k;
    };
    for (int c = cy0; c <= cy1; ++c) {
      const int py = periodOf(c, nc_);
      const auto row = static_cast<std::size_t>(c - py * nc_);
      // The disk's half-width over this row: its nearest y to the particle.
      const double dy = allRows ? 0.0 : std::max({0.0, c * w - yi, yi - (c + 1) * w});
      const double ex = std::sqrt(std::max(0.0, r2 - dy * dy));
      const int cx0 = static_cast<int>(std::floor((xi - ex) * nc_));
      const int cx1 = static_cast<int>(std::floor((xi + ex) * nc_));
      if (cx1 - cx0 + 1 >= nc_) {
        // The disk spans the square (a handful of particles a side): no one image per range.
        images = false;
        add(row, 0, nc_ - 1, 0, 0);
        continue;
      }
      const int p0 = periodOf(cx0, nc_), p1 = periodOf(cx1, nc_);
      if (p0 == p1) {
        add(row, cx0 - p0 * nc_, cx1 - p0 * nc_, p0, py);
      } else {
        add(row, cx0 - p0 * nc_, nc_ - 1, p0, py);
        add(row, 0, cx1 - p1 * nc_, p1, py);
      }
    }
    count_[i] = k;
    nearest += images ? 0 : 1;
  }
  images_ = nearest == 0;
  x0_ = x;
  y0_ = y;
  ++builds_;
}

}  // namespace wctgv::sph
