// Reproducibility of the SPH solver: the same run twice gives the same bits, and so does any
// thread count. Each particle's sums run over its neighbour list's ranges in their order, lanes
// added in a fixed order; the half-pair passes take the list's blocks even then odd, so no two
// threads add into one particle and a thread only decides which blocks it computes
// (NeighbourList::blocks()); the only reductions (the health check's count, holdVolume's serial
// sum) do not depend on the schedule.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "sph/solver.hpp"

namespace wctgv::sph {
namespace {

// Every term the solver has: viscous, Antuono's diffusion (the gradient pass), renormalised
// continuity and shifting (a second neighbour pass).
Scene reproScene() {
  Scene s;
  s.cells = 24;
  s.scales.mach = 0.1;
  s.scales.reynolds = 100;
  s.endTime = 0.05;
  s.writeInterval = 0.05;
  s.sph.diffusion = DensityDiffusion::Antuono;
  s.sph.shifting = true;
  s.sph.motion = ParticleMotion::Lagrangian;  // the Eulerian set: its own test below
  s.sph.filter = 0;
  s.sph.deconvolveAdvection = false;
  return s;
}

Particles run(int threads, const Scene& scene = reproScene()) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  Solver solver(scene);
  solver.advance(0.05, nullptr);
  omp_set_num_threads(before);
  EXPECT_GT(solver.steps(), 10);
  return solver.particles();
}

bool bitIdentical(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Largest |a - b| / max(|b|, scale) over the state; scale keeps near-zero velocities from
// turning round-off into a large relative number.
double maxRelativeDifference(const Particles& a, const Particles& b) {
  double worst = 0;
  auto compare = [&worst](const std::vector<double>& x, const std::vector<double>& y,
                          double scale) {
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max(worst, std::abs(x[i] - y[i]) / std::max(std::abs(y[i]), scale));
  };
  compare(a.x, b.x, 1.0);
  compare(a.y, b.y, 1.0);
  compare(a.u, b.u, 1.0);
  compare(a.v, b.v, 1.0);
  compare(a.rho, b.rho, 1.0);
  return worst;
}

TEST(Reproducibility, SameRunSameThreadsIsBitIdentical) {
  const Particles a = run(2), b = run(2);
  ASSERT_EQ(a.size(), 576u);
  EXPECT_TRUE(bitIdentical(a.x, b.x));
  EXPECT_TRUE(bitIdentical(a.y, b.y));
  EXPECT_TRUE(bitIdentical(a.u, b.u));
  EXPECT_TRUE(bitIdentical(a.v, b.v));
  EXPECT_TRUE(bitIdentical(a.rho, b.rho));
}

TEST(Reproducibility, OneAndTwoThreadsAreBitIdentical) {
  const Particles one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  const double d = maxRelativeDifference(one, two);
  std::cout << "sph 1 vs 2 threads, 24^2 to t = 0.05: max relative difference " << d << "\n";
  // Bit-identical: a thread only decides which particles (or, in the half-pair passes, which
  // blocks of rows) it computes, never the order of a sum (NeighbourList::blocks()).
  EXPECT_EQ(d, 0.0);
}

// The Eulerian set (a viscous pass with the filter's weights and the deconvolved advection's
// passes) found the half-pair passes' race: a window of W lanes past a range that ends at the
// next block's last row rewrote (+0) the first sums of the block after it, which another thread
// was adding into (pair_kernels.inl, forNeighbours). It lost an add in about one run in ten here
// (1e-9 to 5e-3): 40 runs missed it with a chance of about 1.5%, 150 miss it with one of about
// 1e-7 (each run is 24^2 to t = 0.05, a few milliseconds).
TEST(Reproducibility, TheEulerianSetOnTwoThreadsIsTheSameBitsEveryRun) {
  Scene s = reproScene();
  s.sph.motion = ParticleMotion::Eulerian;
  s.sph.filter = 0.05;
  s.sph.deconvolveAdvection = true;
  const Particles one = run(1, s);
  int differ = 0;
  constexpr int runs = 150;
  for (int k = 0; k < runs; ++k) {
    const Particles two = run(2, s);
    differ +=
        bitIdentical(one.u, two.u) && bitIdentical(one.v, two.v) && bitIdentical(one.rho, two.rho)
            ? 0
            : 1;
  }
  EXPECT_EQ(differ, 0) << "of " << runs << " runs on two threads";
}

}  // namespace
}  // namespace wctgv::sph
