// The particles' starting positions: the N x N lattice of cell centres, or a disordered one (each
// site displaced by up to `disorder` dx in x and in y, uniform and seeded), wrapped into [0, 1).
// One definition for the solver's start (sph.disorder) and the exporter's (--perturb), so that a
// code given the exported file starts where the built-in solver does.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace wctgv::sph {

// Into [0, 1): a position just below 0 comes back as 1 - tiny, which may round to 1.
inline double wrapUnit(double x) {
  x -= std::floor(x);
  return x >= 1.0 ? 0.0 : x;
}

// uniform_real_distribution's algorithm is the library's own; this is the same on every one.
inline double uniformFraction(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1p-53;
}

// Particle j N + i at ((i + 0.5) dx, (j + 0.5) dx), x and y each drawn in that order.
inline void latticePositions(int cells, double disorder, std::uint64_t seed,
                             std::vector<double>& x, std::vector<double>& y) {
  const auto n = static_cast<std::size_t>(cells);
  const double dx = 1.0 / cells;
  x.resize(n * n);
  y.resize(n * n);
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      x[j * n + i] = (static_cast<double>(i) + 0.5) * dx;
      y[j * n + i] = (static_cast<double>(j) + 0.5) * dx;
    }
  if (disorder <= 0.0) return;
  std::mt19937_64 rng(seed);
  const double reach = disorder * dx;
  for (std::size_t k = 0; k < n * n; ++k) {
    const double ox = reach * (2.0 * uniformFraction(rng) - 1.0);
    const double oy = reach * (2.0 * uniformFraction(rng) - 1.0);
    x[k] = wrapUnit(x[k] + ox);
    y[k] = wrapUnit(y[k] + oy);
  }
}

}  // namespace wctgv::sph
