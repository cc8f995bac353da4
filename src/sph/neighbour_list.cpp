#include "sph/neighbour_list.hpp"

#include <algorithm>

namespace wctgv::sph {

NeighbourList::NeighbourList(double radius, double skin)
    : radius_(radius), skin_(skin), cells_(radius + skin) {}

std::size_t NeighbourList::bytes() const {
  return (start_.capacity() + index_.capacity() + count_.capacity()) * sizeof(std::int32_t) +
         (x0_.capacity() + y0_.capacity()) * sizeof(double);
}

bool NeighbourList::update(const std::vector<double>& x, const std::vector<double>& y) {
  if (x0_.size() == x.size()) {
    const double limit = 0.25 * skin_ * skin_;  // (skin / 2)^2
    const auto n = static_cast<long>(x.size());
    long moved = 0;
#pragma omp parallel for schedule(static) reduction(+ : moved)
    for (long li = 0; li < n; ++li) {
      const auto i = static_cast<std::size_t>(li);
      const double dx = periodicDelta(x[i] - x0_[i]), dy = periodicDelta(y[i] - y0_[i]);
      moved += dx * dx + dy * dy > limit ? 1 : 0;
    }
    if (moved == 0) return false;
  }
  build(x, y);
  return true;
}

void NeighbourList::build(const std::vector<double>& x, const std::vector<double>& y) {
  cells_.build(x, y);
  const std::size_t n = x.size();
  const double r2 = (radius_ + skin_) * (radius_ + skin_);
  count_.assign(n, 0);
  cells_.forEachParticle([&](std::size_t i) {
    std::int32_t c = 0;
    cells_.forNeighbours(i, x, y, r2, [&c](std::size_t, double, double, double) { ++c; });
    count_[i] = c;
  });
  start_.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + count_[i];
  index_.resize(static_cast<std::size_t>(start_[n]));
  // In the cell list's order, so that a particle's sums run in the same order whatever the
  // thread count.
  cells_.forEachParticle([&](std::size_t i) {
    auto k = static_cast<std::size_t>(start_[i]);
    cells_.forNeighbours(i, x, y, r2, [&](std::size_t j, double, double, double) {
      index_[k++] = static_cast<std::int32_t>(j);
    });
  });
  x0_ = x;
  y0_ = y;
  ++builds_;
}

}  // namespace wctgv::sph
