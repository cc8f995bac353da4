#include "sph/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include "sph/cell_list.hpp"

namespace wctgv::sph {
namespace {

// Rows a side of the disk's radius: thinner rows fit the disk's outline closer (each row's
// nearest y bounds its half-width) but cut the ranges into more, shorter pieces, each padded to
// whole vectors and with its own loop overhead in the pair kernels, and each searched at a
// build; 3 and 4 evaluate about as fast, 3 builds faster.
constexpr double rowsPerReach = 3.0;

// The period that row c (unwrapped, any integer) lies in: floor(c / n).
int periodOf(int c, int n) {
  return c >= 0 ? c / n : -((n - 1 - c) / n);
}

// The first index k in [first, last) of an ascending row with xs[k] >= v (Upper: > v), or last.
// Particle after particle of a row, the bound moves by a neighbour or so: counting the
// elements before it in a few either side of the previous bound (hint) takes no unpredictable
// branches, unlike bisection or a walk; bisect only when the hint is from another row or too
// far. The same index either way.
template <bool Upper>
std::int32_t bound(const double* xs, std::int32_t first, std::int32_t last, double v,
                   std::int32_t hint) {
  const auto before = [v](double xk) { return Upper ? xk <= v : xk < v; };
  if (hint >= first && hint <= last) {
    const std::int32_t a = std::max(first, hint - 4), b = std::min(last, hint + 4);
    if ((a == first || before(xs[a - 1])) && (b == last || !before(xs[b]))) {
      std::int32_t k = a;
      for (std::int32_t j = a; j < b; ++j) k += before(xs[j]) ? 1 : 0;
      return k;
    }
  }
  return static_cast<std::int32_t>(std::partition_point(xs + first, xs + last, before) - xs);
}

}  // namespace

NeighbourList::NeighbourList(double radius, double skin)
    : reach_((radius + skin) * (1.0 + 1e-9) + 1e-12), skin_(skin) {
  nr_ = std::max(1, static_cast<int>(std::floor(rowsPerReach / reach_)));
  const int rows = std::min(nr_, static_cast<int>(std::ceil(2.0 * reach_ * nr_)) + 1);
  stride_ = 2 * rows;
  rowStart_.assign(static_cast<std::size_t>(nr_) + 1, 0);
}

std::size_t NeighbourList::bytes() const {
  return (rowStart_.capacity() + order_.capacity() + row_.capacity() + count_.capacity() +
          ranges_.capacity() + blocks_.capacity()) *
             sizeof(std::int32_t) +
         (x0_.capacity() + y0_.capacity()) * sizeof(double);
}

int NeighbourList::rowOf(double y) const {
  return std::max(0, std::min(nr_ - 1, static_cast<int>(y * nr_)));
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
  row_.resize(n);
  order_.resize(n);
  std::fill(rowStart_.begin(), rowStart_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    row_[i] = rowOf(y[i]);
    ++rowStart_[static_cast<std::size_t>(row_[i]) + 1];
  }
  for (std::size_t c = 1; c < rowStart_.size(); ++c) rowStart_[c] += rowStart_[c - 1];
  std::vector<std::int32_t> cursor(rowStart_.begin(), rowStart_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order_[static_cast<std::size_t>(cursor[static_cast<std::size_t>(row_[i])]++)] =
        static_cast<std::int32_t>(i);
  // Ties in x by the original index: a total order, so the permutation is the same whichever
  // sort algorithm or thread count; the rows are short, and sorting them is a small part of a
  // build.
  for (std::size_t c = 0; c + 1 < rowStart_.size(); ++c)
    std::sort(order_.begin() + rowStart_[c], order_.begin() + rowStart_[c + 1],
              [&x](std::int32_t a, std::int32_t b) {
                const double xa = x[static_cast<std::size_t>(a)],
                             xb = x[static_cast<std::size_t>(b)];
                return xa < xb || (xa == xb && a < b);
              });
  return order_;
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  const auto stride = static_cast<std::size_t>(stride_);
  count_.assign(n, 0);
  ranges_.assign(3 * stride * n, 0);
  const double w = 1.0 / nr_, r2 = reach_ * reach_;
  const auto rows = static_cast<std::size_t>(nr_);
  const auto count = static_cast<long>(n);
  const double* xs = x.data();
  long nearest = 0;
#pragma omp parallel reduction(+ : nearest)
  {
    // Per row and image, where this thread's previous search in it ended (lower, upper).
    std::vector<std::int32_t> hint(6 * rows, -1);
#pragma omp for schedule(static)
    for (long li = 0; li < count; ++li) {
      const auto i = static_cast<std::size_t>(li);
      const double xi = x[i], yi = y[i];
      int cy0 = static_cast<int>(std::floor((yi - reach_) * nr_));
      int cy1 = static_cast<int>(std::floor((yi + reach_) * nr_));
      const bool allRows = cy1 - cy0 + 1 >= nr_;
      if (allRows) {
        cy0 = 0;
        cy1 = nr_ - 1;
      }
      std::int32_t* out = &ranges_[3 * stride * i];
      int k = 0;
      bool images = !allRows;
      // The row's particles with x in [lo, hi] (sorted by x at sort(), so a contiguous range),
      // seen at x_j + (ox, oy).
      auto add = [&](std::size_t row, double lo, double hi, int ox, int oy) {
        const std::int32_t first = rowStart_[row], last = rowStart_[row + 1];
        std::int32_t* h = &hint[2 * (3 * row + static_cast<std::size_t>(ox + 1))];
        h[0] = bound<false>(xs, first, last, lo, h[0]);
        h[1] = bound<true>(xs, h[0], last, hi, h[1]);
        if (h[0] == h[1]) return;
        out[3 * k] = h[0];
        out[3 * k + 1] = h[1];
        out[3 * k + 2] = 3 * (oy + 1) + ox + 1;
        ++k;
      };
      for (int c = cy0; c <= cy1; ++c) {
        const int py = periodOf(c, nr_);
        const auto row = static_cast<std::size_t>(c - py * nr_);
        // The disk's half-width over this row: its nearest y to the particle. A pair within
        // reach has |x_i - x_j| at most that, so the x extent is exact for the row.
        const double dy = allRows ? 0.0 : std::max({0.0, c * w - yi, yi - (c + 1) * w});
        const double ex = std::sqrt(std::max(0.0, r2 - dy * dy));
        const double lo = xi - ex, hi = xi + ex;
        if (hi - lo >= 1.0) {
          // The disk spans the square (a handful of particles a side): no one image per range.
          images = false;
          add(row, -1.0, 2.0, 0, 0);
          continue;
        }
        // Narrower than the period: a particle falls in one image's interval at most.
        if (lo < 0.0) add(row, lo + 1.0, 1.0, -1, py);
        add(row, std::max(lo, 0.0), std::min(hi, 1.0), 0, py);
        if (hi > 1.0) add(row, 0.0, hi - 1.0, 1, py);
      }
      count_[i] = k;
      nearest += images ? 0 : 1;
    }
  }
  images_ = nearest == 0;
  // A particle's neighbours reach at most floor(reach nr) <= rowsPerReach rows above its own.
  const int perBlock = static_cast<int>(std::ceil(rowsPerReach));
  int blocks = 4 * (nr_ / (4 * perBlock));
  if (blocks == 0 && nr_ >= 2 * perBlock) blocks = 2;
  if (!images_ || blocks == 0) blocks = 1;
  blocks_.resize(static_cast<std::size_t>(blocks) + 1);
  for (int b = 0; b <= blocks; ++b)
    blocks_[static_cast<std::size_t>(b)] =
        rowStart_[static_cast<std::size_t>(static_cast<long>(b) * nr_ / blocks)];
  x0_ = x;
  y0_ = y;
  ++builds_;
}

}  // namespace wctgv::sph
