// The particles' vorticity measure applied to the exact field sampled at the particles: what it
// gets wrong there is the measure's own error, which must stay far below any solver's.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic/wctgv_solution.hpp"
#include "metrics/norms.hpp"
#include "metrics/particle_vorticity.hpp"
#include "scene/scene.hpp"
#include "sph/solution.hpp"

namespace wctgv::metrics {
namespace {

// The relative L2 error of the measure on the exact wc field at t = 0.5 on the N x N lattice,
// each particle moved by up to `perturb` dx.
double relativeError(int n, double perturb) {
  Scene s;
  s.cells = n;
  s.scales.reynolds = 100;
  const analytic::Solution exact(sph::solutionParameters(s));
  const std::size_t count = static_cast<std::size_t>(n) * n;
  std::vector<double> x(count), y(count), u(count), v(count), w(count), volume(count, 1.0 / static_cast<double>(count));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-perturb / n, perturb / n);
  for (std::size_t k = 0; k < count; ++k) {
    x[k] = (static_cast<double>(k % static_cast<std::size_t>(n)) + 0.5) / n + d(rng);
    y[k] = (static_cast<double>(k / static_cast<std::size_t>(n)) + 0.5) / n + d(rng);
    x[k] -= std::floor(x[k]);
    y[k] -= std::floor(y[k]);
  }
  exact.evaluate(0.5, x.data(), y.data(), count, {u.data(), v.data(), nullptr, nullptr, w.data()});
  const auto omega = particleVorticity(x, y, u, v, 1.0 / n);
  return errorNorms(omega, w, volume, 1).l2Rel;
}

TEST(ParticleVorticity, OnTheExactFieldItErrsBelow1e4At64) {
  // Issue 24's bound; the renormalised SPH curl it replaces erred by 1.7e-2 here (1.1e-5).
  EXPECT_LT(relativeError(64, 0.0), 1e-4);
}

TEST(ParticleVorticity, ItConvergesAndStaysAccurateOnADisorderedLattice) {
  const double e32 = relativeError(32, 0.0), e64 = relativeError(64, 0.0);
  // O((kh)^4): 16x when h halves (measured 1.78e-4 at 32^2, 1.12e-5 at 64^2, 7.0e-7 at 128^2).
  EXPECT_GT(e32 / e64, 12.0) << e32 << " " << e64;
  // Exact for cubics wherever the particles are: moved by up to 0.1 dx, 2.25e-5.
  EXPECT_LT(relativeError(64, 0.1), 1e-4);
}

}  // namespace
}  // namespace wctgv::metrics
