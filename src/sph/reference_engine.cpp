// The reference engine (Engine::Reference): the cell list walked pair by pair, scalar, each
// particle summing all its pairs itself, with the physics of pair_physics.hpp on one lane. The
// vector engine (its list, its lanes, its half pairs) is tested against it, and the benchmark's
// baseline is it.
#include <cmath>

#include "sph/pair_physics.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {
namespace {

// pair_physics.hpp's lane type here: one partner at a time.
struct Lanes {
  using L = double;
  static double positive(double a) { return a > 0.0 ? a : 0.0; }
  static double power(double a, double e) { return std::pow(a, e); }
};

// Particle j's values; an array the pass does not read is null.
struct Partner {
  std::size_t j;
  const double *u_, *v_, *rho_, *V_, *P_, *gX_, *gY_, *tU_, *tV_;
  double u() const { return u_[j]; }
  double v() const { return v_[j]; }
  double rho() const { return rho_[j]; }
  double V() const { return V_[j]; }
  double P() const { return P_[j]; }
  double gX() const { return gX_[j]; }
  double gY() const { return gY_[j]; }
  double tu() const { return tU_[j]; }
  double tv() const { return tV_[j]; }
};

// Particle i's own share of each pair; j takes its own when it is the particle summed.
struct OwnShare {
  double* own;
  void i(int k, double a) const { own[k] += a; }
  void j(int, double) const {}
};

}  // namespace

void Solver::referenceRates(const Particles& s, const kernels::RateTerms& t, Rate& r) {
  physics::withRateVariant(t, [&](auto variant) { referenceRatesFor<decltype(variant)>(s, t, r); });
}

template <class Var>
void Solver::referenceRatesFor(const Particles& s, const kernels::RateTerms& t, Rate& r) {
  using namespace physics;
  const double R2 = pairKernel_.R2, invH = pairKernel_.invH;
  const RateConstants c(pairKernel_, t);
  const double* V = volume_.data();
  const double* P = pressure_.data();
  cells_.forEachParticle([&](std::size_t i) {
    const RateSelf<double> me{s.u[i],
                              s.v[i],
                              s.rho[i],
                              c.own * P[i],
                              V[i],
                              Var::antuono ? t.gradRhoX[i] : 0.0,
                              Var::antuono ? t.gradRhoY[i] : 0.0,
                              Var::tilde ? t.tildeU[i] : 0.0,
                              Var::tilde ? t.tildeV[i] : 0.0};
    double own[rateSlots] = {};
    const OwnShare sink{own};
    std::uint64_t count = 0;
    cells_.forNeighbours(i, s.x, s.y, R2, [&](std::size_t j, double dx, double dy, double r2) {
      ++count;
      const Partner pj{j, s.u.data(), s.v.data(), s.rho.data(), V,
                       P, t.gradRhoX, t.gradRhoY, t.tildeU,     t.tildeV};
      ratePair<Lanes, Var>(c, me, pj, dx, dy, std::sqrt(r2) * invH, sink);
    });
    pairsPerParticle_[i] = count;
    auto take = [&own](int k) { return own[k]; };
    const ParticleRate q = t.renormalised
                               ? finishRatePair<Var, true>(t, i, s.u[i], s.v[i], s.rho[i], take)
                               : finishRatePair<Var, false>(t, i, s.u[i], s.v[i], s.rho[i], take);
    r.rho[i] = q.rho;
    r.u[i] = q.u;
    r.v[i] = q.v;
    r.x[i] = q.x;
    r.y[i] = q.y;
  });
}

void Solver::referenceDensity(const Particles& s, const kernels::DensityOutputs& o) {
  physics::withDensityVariant(o, [&](auto shift, auto velocity, auto moments, auto fit) {
    referenceDensityFor<decltype(shift)::value, decltype(velocity)::value, decltype(moments)::value,
                        decltype(fit)::value>(s, o);
  });
}

template <int Shift, bool Velocity, bool Moments, bool Fit>
void Solver::referenceDensityFor(const Particles& s, const kernels::DensityOutputs& o) {
  using namespace physics;
  const kernels::Kernel& w = pairKernel_;
  const DensityConstants c{w.G,
                           Shift ? w.A / o.shift->w0 : 0.0,
                           Shift ? o.shift->R : 0.0,
                           Shift ? o.shift->e : 0.0,
                           Fit ? o.fit->wide : 0.0,
                           Fit ? o.fit->narrow : 0.0};
  const double* V = volume_.data();
  cells_.forEachParticle([&](std::size_t i) {
    const DensitySelf<double> me{s.rho[i], V[i], s.u[i], s.v[i]};
    double own[densitySlots] = {};
    const OwnShare sink{own};
    cells_.forNeighbours(i, s.x, s.y, w.R2, [&](std::size_t j, double dx, double dy, double r2) {
      const Partner pj{j,       s.u.data(), s.v.data(), s.rho.data(), V,
                       nullptr, nullptr,    nullptr,    nullptr,      nullptr};
      densityPair<Lanes, Shift, Velocity, Moments, Fit>(c, me, pj, dx, dy, std::sqrt(r2) * w.invH,
                                                        sink);
    });
    finishDensityPair<Shift, Velocity, Moments, Fit>(o, i, [&own](int k) { return own[k]; });
  });
}

void Solver::referenceShifting(const Particles& s, const kernels::Shifting& shift) {
  if (shift.e == 4.0)
    referenceShiftingFor<1>(s, shift);
  else
    referenceShiftingFor<2>(s, shift);
}

template <int Shift>
void Solver::referenceShiftingFor(const Particles& s, const kernels::Shifting& shift) {
  const kernels::Kernel& w = pairKernel_;
  const physics::DensityConstants c{w.G, w.A / shift.w0, shift.R, shift.e};
  const double* V = volume_.data();
  cells_.forEachParticle([&](std::size_t i) {
    double own[physics::densitySlots] = {};
    const OwnShare sink{own};
    cells_.forNeighbours(i, s.x, s.y, w.R2, [&](std::size_t j, double dx, double dy, double r2) {
      const Partner pj{j,       nullptr, nullptr, nullptr, V,
                       nullptr, nullptr, nullptr, nullptr, nullptr};
      physics::shiftingPair<Lanes, Shift>(c, pj, dx, dy, std::sqrt(r2) * w.invH, sink);
    });
    physics::shiftingVelocityOf(own[physics::SX], own[physics::SY], shift, i);
  });
}

}  // namespace wctgv::sph
