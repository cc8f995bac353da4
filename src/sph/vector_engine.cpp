// The vector engine (Engine::Vector, the default): the neighbour list in its sorted order and the
// vectorised passes of pair_kernels.hpp, and the per-particle arrays kept in the list's order.
#include <algorithm>
#include <cmath>

#include "sph/pair_kernels.hpp"
#include "sph/rate_finish.hpp"
#include "sph/renormalisation.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {

void Solver::vectorRates(const Particles& s, Rate& r) {
  if (list_.due(s.x, s.y)) {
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
  stageFields(s);
  const kernels::Table& k = kernels::best();
  const std::size_t count = s.size();
  const std::size_t stride = kernels::scratchStride(count);
  const std::size_t scratch = kernels::scratchSlots * stride;
  if (sums_.size() != scratch) sums_.assign(scratch, 0.0);
  const kernels::Scratch sc{sums_.data(), stride};
  const kernels::Fields f{s.x.data(),   s.y.data(),     s.u.data(),      s.v.data(),
                          s.rho.data(), volume_.data(), pressure_.data()};
  const kernels::Neighbours nb = neighbours();
  const kernels::Kernel& w = pairKernel_;
  const DensityDiffusion d = diffusion();
  const bool shiftNow = shiftsNow(s);
  const kernels::Shifting shift{scene_.sph.shiftStrength * kernel_.h(),
                                scene_.sph.shiftR,
                                scene_.sph.shiftN,
                                kernel_.value(1.0 / scene_.cells),
                                shiftBound,
                                shiftU_.data(),
                                shiftV_.data()};
  bool shifted = false;
  if (d == DensityDiffusion::Antuono || deconvolution_ > 0) {
    const bool grad = d == DensityDiffusion::Antuono;
    renormalisation_.resize(3 * count);
    k.densityDerivatives(count, f, nb, w, grad ? gradRhoX_.data() : nullptr,
                         grad ? gradRhoY_.data() : nullptr,
                         deconvolution_ > 0 ? lapRho_.data() : nullptr, renormalisation_.data(),
                         shiftNow ? &shift : nullptr, lapU_.empty() ? nullptr : lapU_.data(),
                         lapV_.empty() ? nullptr : lapV_.data(), latticeTrace_, sc);
    shifted = shiftNow;
  }
  deconvolve(s);
  if (shiftNow && !shifted)
    k.shiftingVelocity(count, f, nb, w, shift.C, shift.R, shift.e, shift.w0, shift.bound, shift.su,
                       shift.sv);
  k.rates(count, f, nb, w, rateTerms(),
          kernels::Rates{r.rho.data(), r.u.data(), r.v.data(), r.x.data(), r.y.data(),
                         pairsPerParticle_.data()},
          sc);
  for (std::uint64_t c : pairsPerParticle_) pairs_ += c;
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
