// The particle measure's own kernel: the centre pressure's width is the file's smoothing length
// where it has one, else kCentreHOverDx spacings, never the built-in SPH's setting.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "metrics/exact.hpp"
#include "metrics/particle_errors.hpp"
#include "particles/fields.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {
namespace {

constexpr int kCells = 32;

// The N x N lattice at t = 0 with p off the exact value by r^2, r the distance to the centre:
// the Shepard interpolation at the centre then gives sum W(r, h) r^2 / sum W(r, h), which
// grows as h^2 and so tells one width from another.
particles::Resolved lattice(const Exact& exact, double hOverDx) {
  particles::Resolved f;
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      f.x.push_back((i + 0.5) / kCells);
      f.y.push_back((j + 0.5) / kCells);
    }
  const std::size_t n = f.x.size();
  f.u.assign(n, 0.0);
  f.v.assign(n, 0.0);
  f.p.resize(n);
  exact.evaluate(0.0, f.x.data(), f.y.data(), n, 0.0, 0.0, {nullptr, nullptr, f.p.data()});
  for (std::size_t k = 0; k < n; ++k)
    f.p[k] += std::pow(f.x[k] - 0.5, 2) + std::pow(f.y[k] - 0.5, 2);
  if (hOverDx > 0) f.h.assign(n, hOverDx / kCells);
  return f;
}

// Wendland C2's shape (its constant cancels), written out here rather than taken from sph/.
double expectedError(double h) {
  double sw = 0, swe = 0;
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      const double dx = (i + 0.5) / kCells - 0.5, dy = (j + 0.5) / kCells - 0.5;
      const double q = std::hypot(dx, dy) / h;
      if (q >= 2) continue;
      const double w = std::pow(1 - q / 2, 4) * (2 * q + 1);
      sw += w;
      swe += w * (dx * dx + dy * dy);
    }
  return swe / sw;
}

TEST(ParticleErrors, TheCentrePressureUsesTheFilesSmoothingLength) {
  Scene scene;
  scene.cells = kCells;
  scene.sph.hOverDx = 3;  // the built-in solver's setting, which the measure must not read
  const AnalyticExact exact(scene.solutionParameters());
  std::size_t wrapped = 0;
  // PySPH's own default, h/dx 1.
  const ParticleSamples one = particleSamples(scene, lattice(exact, 1.0), false, wrapped);
  EXPECT_DOUBLE_EQ(one.h, 1.0 / kCells);
  const double dx = 1.0 / kCells;
  const double want = expectedError(dx);
  EXPECT_NEAR(particleCentrePressure(scene, exact, one, 0.0) - exact.centrePressure(0.0), want,
              1e-12 * want);
  // The widths differ enough for the test to tell them: (h/dx)^2 apart, about.
  EXPECT_GT(expectedError(kCentreHOverDx * dx), 4 * want);
  EXPECT_GT(expectedError(3 * dx), 4 * want);

  // Without a smoothing length: the measure's default width.
  const ParticleSamples none = particleSamples(scene, lattice(exact, 0), false, wrapped);
  EXPECT_EQ(none.h, 0.0);
  const double fallback = expectedError(kCentreHOverDx * dx);
  EXPECT_NEAR(particleCentrePressure(scene, exact, none, 0.0) - exact.centrePressure(0.0),
              fallback, 1e-12 * fallback);
}

}  // namespace
}  // namespace wctgv::metrics
