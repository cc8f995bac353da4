// The vector engine (neighbour list + vectorised kernels, every instruction set this CPU runs)
// against the scalar reference engine that walks the cell list pair by pair.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

#include "sph/neighbour_list.hpp"
#include "sph/pair_kernels.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {
namespace {

Scene sceneWith(double reynolds, DensityDiffusion diffusion, bool shifting,
                PressureGradient gradient) {
  Scene s;
  s.cells = 24;
  s.scales.mach = 0.1;
  s.scales.reynolds = reynolds;
  s.endTime = 0.05;
  s.writeInterval = 0.05;
  s.sph.diffusion = diffusion;
  s.sph.shifting = shifting;
  s.sph.pressureGradient = gradient;
  return s;
}

// Largest difference over the particles, relative to each field's scale (rho - 1 to eps).
double difference(const Particles& a, const Particles& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max({d, std::abs(a.x[i] - b.x[i]), std::abs(a.y[i] - b.y[i]),
                  std::abs(a.u[i] - b.u[i]), std::abs(a.v[i] - b.v[i]),
                  std::abs(a.rho[i] - b.rho[i]) / 0.01});
  }
  return d;
}

TEST(VectorEngine, EqualsTheScalarReferenceForEveryTerm) {
  const double inf = std::numeric_limits<double>::infinity();
  using D = DensityDiffusion;
  for (const Scene& s :
       {sceneWith(100, D::Antuono, true, PressureGradient::Consistent),
        sceneWith(inf, D::MolteniColagrossi, false, PressureGradient::Symmetric),
        sceneWith(inf, D::None, true, PressureGradient::Symmetric),
        sceneWith(100, D::MolteniColagrossi, false, PressureGradient::Consistent)}) {
    Solver vector(s, Engine::Vector), reference(s, Engine::Reference);
    vector.advance(0.05);
    reference.advance(0.05);
    ASSERT_EQ(vector.steps(), reference.steps());
    EXPECT_EQ(vector.pairInteractions(), reference.pairInteractions());
    // Measured 2.2e-14 to 4.4e-14: the same sums in another order.
    EXPECT_LT(difference(vector.particles(), reference.particles()), 1e-10)
        << toString(s.sph.diffusion) << " " << toString(s.sph.pressureGradient);
    EXPECT_GT(vector.neighbourListBuilds(), 1) << "the list is rebuilt as the particles move";
    EXPECT_LT(vector.neighbourListBuilds(), vector.steps() * 4) << "and reused between builds";
  }
}

TEST(VectorEngine, EveryInstructionSetGivesTheSameDensityDerivatives) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::size_t n = 900;
  std::vector<double> x(n), y(n), u(n), v(n), rho(n), V(n, 1.0 / n), P(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = uni(rng);
    y[i] = uni(rng);
    rho[i] = 1.0 + 0.01 * std::sin(6.0 * x[i]) * std::cos(4.0 * y[i]);
  }
  const double h = 0.05;
  NeighbourList list(2 * h, 0.3 * h);
  list.update(x, y);
  const kernels::Fields f{x.data(), y.data(), u.data(), v.data(), rho.data(), V.data(), P.data()};
  const kernels::Neighbours nb{list.start().data(), list.index().data()};
  const kernels::Kernel w{4 * h * h, 1 / h, -5.0 * 7.0 / (4.0 * M_PI * std::pow(h, 4)),
                          7.0 / (4.0 * M_PI * h * h)};
  std::vector<kernels::Table> tables{kernels::generic::table()};
  if (kernels::avx2::supported()) tables.push_back(kernels::avx2::table());
  if (kernels::avx512::supported()) tables.push_back(kernels::avx512::table());
  std::vector<double> gx0(n), gy0(n), lap0(n), gx(n), gy(n), lap(n);
  tables[0].densityDerivatives(n, f, nb, w, gx0.data(), gy0.data(), lap0.data());
  double scale = 0;
  for (double g : gx0) scale = std::max(scale, std::abs(g));
  ASSERT_GT(scale, 0.01);
  for (const auto& t : tables) {
    t.densityDerivatives(n, f, nb, w, gx.data(), gy.data(), lap.data());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(gx[i], gx0[i], 1e-12 * scale) << t.isa << " particle " << i;
      EXPECT_NEAR(lap[i], lap0[i], 1e-12 * std::abs(lap0[i]) + 1e-12) << t.isa;
    }
  }
  EXPECT_STREQ(kernels::best().isa, tables.back().isa);
}

TEST(NeighbourList, HoldsEveryPairWithinTheRadiusUntilAParticleMovesHalfTheSkin) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::size_t n = 500;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = uni(rng);
    y[i] = uni(rng);
  }
  const double radius = 0.1, skin = 0.02;
  NeighbourList list(radius, skin);
  EXPECT_TRUE(list.update(x, y));
  EXPECT_FALSE(list.update(x, y));
  // Every particle moves 0.45 skin: the list still holds every pair within the radius.
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * uni(rng);
    x[i] = std::fmod(x[i] + 0.45 * skin * std::cos(a) + 1.0, 1.0);
    y[i] = std::fmod(y[i] + 0.45 * skin * std::sin(a) + 1.0, 1.0);
  }
  EXPECT_FALSE(list.update(x, y));
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::int32_t> held(list.index().begin() + list.start()[i],
                                list.index().begin() + list.start()[i + 1]);
    for (std::size_t j = 0; j < n; ++j) {
      const double dx = periodicDelta(x[i] - x[j]), dy = periodicDelta(y[i] - y[j]);
      if (j != i && dx * dx + dy * dy < radius * radius) {
        EXPECT_TRUE(held.count(static_cast<std::int32_t>(j))) << i << " " << j;
      }
    }
  }
  x[7] = std::fmod(x[7] + 0.6 * skin, 1.0);
  EXPECT_TRUE(list.update(x, y)) << "one particle past half the skin rebuilds";
  EXPECT_EQ(list.builds(), 2);
}

}  // namespace
}  // namespace wctgv::sph
