#include "sph/cell_list.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace wctgv::sph {

CellList::CellList(double radius) {
  // Three cells a side at least, so the 3 x 3 block never holds one cell twice.
  nc_ = std::max(3, static_cast<int>(std::floor(1.0 / radius)));
  start_.assign(static_cast<std::size_t>(nc_) * nc_ + 1, 0);
}

void CellList::build(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  cellOfParticle_.resize(n);
  order_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int c = cellOf(x[i], y[i]);
    cellOfParticle_[i] = c;
    ++start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  cursor_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    order_[static_cast<std::size_t>(cursor_[static_cast<std::size_t>(cellOfParticle_[i])]++)] =
        static_cast<std::int32_t>(i);
}

void CellList::neighbourCells(int c, int out[9]) const {
  const int cx = c % nc_, cy = c / nc_;
  int k = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = (cx + dx + nc_) % nc_, y = (cy + dy + nc_) % nc_;
      out[k++] = y * nc_ + x;
    }
}

}  // namespace wctgv::sph
