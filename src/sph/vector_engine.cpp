// The vector engine (Engine::Vector, the default): the neighbour list in its sorted order and the
// vectorised passes of pair_kernels.hpp, and the per-particle arrays kept in the list's order;
#include <algorithm>
#include <cmath>

#include "sph/pair_kernels.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {

void Solver::vectorList(const Particles& s) {
  if (!list_.due(s.x, s.y)) return;
  // The vector engine's positions are wrapped into the square only here (the list's ranges
  // name each neighbour's periodic image until the next build): s's and, by the same whole
  // periods, the step's base p_'s, so that the later stages stay continuous with s.
  Particles& stage = &s == &p_ ? p_ : stage_;
  const auto count = static_cast<long>(s.size());
  const bool base = &s != &p_;
#pragma omp parallel for schedule(static)
  for (long li = 0; li < count; ++li) {
    const auto i = static_cast<std::size_t>(li);
    const double mx = std::floor(stage.x[i]), my = std::floor(stage.y[i]);
    stage.x[i] = std::min(1.0, stage.x[i] - mx);
    stage.y[i] = std::min(1.0, stage.y[i] - my);
    if (base) {
      p_.x[i] -= mx;
      p_.y[i] -= my;
    }
  }
  // reorder() moves s with the rest.
  reorder(list_.sort(s.x, s.y));
  list_.build(s.x, s.y);
}

kernels::Fields Solver::fields(const Particles& s) const {
  return kernels::Fields{s.x.data(),   s.y.data(),     s.u.data(),      s.v.data(),
                         s.rho.data(), volume_.data(), pressure_.data()};
}

kernels::Scratch Solver::scratch(std::size_t n) {
  const std::size_t stride = kernels::scratchStride(n);
  const std::size_t size = kernels::scratchSlots * stride;
  if (sums_.size() != size) sums_.assign(size, 0.0);
  return kernels::Scratch{sums_.data(), stride};
}

void Solver::vectorDensity(const Particles& s, const kernels::DensityOutputs& o) {
  kernels::best().densityDerivatives(s.size(), fields(s), neighbours(), pairKernel_, o,
                                     scratch(s.size()));
}

void Solver::vectorShifting(const Particles& s, const kernels::Shifting& shift) {
  kernels::best().shiftingVelocity(s.size(), fields(s), neighbours(), pairKernel_, shift);
}

void Solver::vectorRates(const Particles& s, const kernels::RateTerms& t, Rate& r) {
  kernels::best().rates(s.size(), fields(s), neighbours(), pairKernel_, t,
                        kernels::Rates{r.rho.data(), r.u.data(), r.v.data(), r.x.data(), r.y.data(),
                                       pairsPerParticle_.data()},
                        scratch(s.size()));
}

kernels::Neighbours Solver::neighbours() const {
  return kernels::Neighbours{
      list_.count().data(), list_.ranges().data(), static_cast<std::size_t>(list_.stride()),
      list_.images(),       list_.blocks().data(), static_cast<int>(list_.blocks().size()) - 1};
}

void Solver::reorder(const std::vector<std::int32_t>& order) {
  const auto n = static_cast<long>(order.size());
  scratch_.resize(order.size());
  auto permute = [&](std::vector<double>& a) {
    if (a.empty()) return;
#pragma omp parallel for schedule(static)
    for (long k = 0; k < n; ++k)
      scratch_[static_cast<std::size_t>(k)] = a[static_cast<std::size_t>(order[k])];
    a.swap(scratch_);
  };
  for (Particles* q : {&p_, &stage_})
    for (std::vector<double>* a : {&q->x, &q->y, &q->u, &q->v, &q->rho, &q->m}) permute(*a);
  for (std::vector<double>* a : {&acc_.x, &acc_.y, &acc_.u, &acc_.v, &acc_.rho, &shiftU_, &shiftV_})
    permute(*a);
  std::vector<std::int32_t> ids(ids_.size());
  for (std::size_t k = 0; k < ids.size(); ++k) ids[k] = ids_[static_cast<std::size_t>(order[k])];
  ids_.swap(ids);
}

}  // namespace wctgv::sph
