// The vector engine (neighbour list + vectorised kernels, every instruction set this CPU runs)
// against the scalar reference engine that walks the cell list pair by pair.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "sph/laplacian_fit.hpp"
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
  // Lagrangian particles, no filter: the list rebuilt as they move (the Eulerian set below).
  s.sph.motion = ParticleMotion::Lagrangian;
  s.sph.filter = 0;
  s.sph.filterOrder = FilterOrder::Fourth;
  s.sph.deconvolveAdvection = false;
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

// The Lagrangian preset at Re 100: the viscous fit beside the sixth-order filter's moments.
Scene lagrangianPreset() {
  Scene s = sceneWith(100, DensityDiffusion::Antuono, true, PressureGradient::Consistent);
  s.sph = sphPreset(ParticleMotion::Lagrangian);
  return s;
}

Scene tiny() {
  Scene s = sceneWith(100, DensityDiffusion::Antuono, true, PressureGradient::Consistent);
  s.cells = 8;  // the kernel's disk spans the square: the list's nearest-image mode
  return s;
}

TEST(VectorEngine, EqualsTheScalarReferenceForEveryTerm) {
  const double inf = std::numeric_limits<double>::infinity();
  using D = DensityDiffusion;
  for (const Scene& s : {sceneWith(100, D::Antuono, true, PressureGradient::Consistent), tiny(),
                         sceneWith(inf, D::MolteniColagrossi, false, PressureGradient::Symmetric),
                         sceneWith(inf, D::None, true, PressureGradient::Symmetric),
                         sceneWith(100, D::MolteniColagrossi, false, PressureGradient::Consistent),
                         lagrangianPreset()}) {
    Solver vector(s, Engine::Vector), reference(s, Engine::Reference);
    vector.advance(0.05);
    reference.advance(0.05);
    ASSERT_EQ(vector.steps(), reference.steps());
    // Lattice pairs at exactly the radius (5 dx at h/dx 2.5: 12 a particle, (5, 0) and (3, 4)
    // and their turns) have zero weight and fall either side of it by round-off, the vector
    // engine deciding each pair once from its lower index (208 of 1.95e6 at 24^2); only they
    // may differ, at the first step, before the lattice moves.
    EXPECT_NEAR(static_cast<double>(vector.pairInteractions()),
                static_cast<double>(reference.pairInteractions()),
                12.0 * static_cast<double>(s.cells * s.cells));
    // Measured 2.2e-14 to 4.4e-14: the same sums in another order.
    EXPECT_LT(difference(vector.particles(), reference.particles()), 1e-10)
        << toString(s.sph.diffusion) << " " << toString(s.sph.pressureGradient);
    EXPECT_GT(vector.neighbourListBuilds(), 1) << "the list is rebuilt as the particles move";
    EXPECT_LT(vector.neighbourListBuilds(), vector.steps() * 4) << "and reused between builds";
  }
}

// Eulerian particles with the velocity filter and the deconvolved advection (the defaults),
// inviscid and viscous: the sixth-order filter's three kernels are folded into the viscous ones,
// the ALE velocity is -u at every stage, the advection's sums are each engine's own, and the
// results agree.
TEST(VectorEngine, EqualsTheScalarReferenceWithEulerianParticlesAndTheFilter) {
  for (const double reynolds : {std::numeric_limits<double>::infinity(), 100.0}) {
    Scene s = sceneWith(reynolds, DensityDiffusion::Antuono, true, PressureGradient::Consistent);
    s.sph = SphParams{};  // the defaults: Eulerian, the sixth-order filter, u~
    Solver vector(s, Engine::Vector), reference(s, Engine::Reference);
    vector.advance(0.05);
    reference.advance(0.05);
    EXPECT_LT(difference(vector.particles(), reference.particles()), 1e-10) << reynolds;
    EXPECT_EQ(vector.neighbourListBuilds(), 1) << "the particles do not move";
    s.sph.filter = 0;
    Solver plain(s);
    plain.advance(0.05);
    EXPECT_GT(difference(vector.particles(), plain.particles()), 1e-6) << "the filter acts";
    s.sph.filter = SphParams{}.filter;
    s.sph.deconvolveAdvection = false;
    Solver plainAdvection(s);
    plainAdvection.advance(0.05);
    EXPECT_GT(difference(vector.particles(), plainAdvection.particles()), 1e-8)
        << "the deconvolution acts";
  }
}

// 900 particles at random in the square, in the list's order, with smooth fields on them: what
// each instruction set's kernels are compared on.
struct RandomSet {
  static constexpr std::size_t n = 900;
  static constexpr double h = 0.05;
  std::vector<double> x, y, u, v, rho, V, P;
  NeighbourList list{2 * h, 0.3 * h};
  std::vector<kernels::Table> tables{kernels::generic::table()};
  std::vector<double> sums = std::vector<double>(kernels::scratchSlots * kernels::scratchStride(n));

  RandomSet() : x(n), y(n), u(n), v(n), rho(n), V(n, 1.0 / n), P(n) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = uni(rng);
      y[i] = uni(rng);
    }
    const std::vector<std::int32_t> order = list.sort(x, y);
    for (std::vector<double>* a : {&x, &y}) {
      std::vector<double> sorted(n);
      for (std::size_t k = 0; k < n; ++k) sorted[k] = (*a)[static_cast<std::size_t>(order[k])];
      a->swap(sorted);
    }
    for (std::size_t i = 0; i < n; ++i) {
      rho[i] = 1.0 + 0.01 * std::sin(6.0 * x[i]) * std::cos(4.0 * y[i]);
      u[i] = std::sin(2 * M_PI * x[i]) * std::cos(2 * M_PI * y[i]);
      v[i] = -std::cos(2 * M_PI * x[i]) * std::sin(2 * M_PI * y[i]);
      P[i] = 100.0 * (rho[i] - 1.0);
    }
    list.build(x, y);
    if (kernels::avx2::supported()) tables.push_back(kernels::avx2::table());
    if (kernels::avx512::supported()) tables.push_back(kernels::avx512::table());
  }
  kernels::Fields fields() const {
    return {x.data(), y.data(), u.data(), v.data(), rho.data(), V.data(), P.data()};
  }
  kernels::Neighbours neighbours() const {
    return {list.count().data(), list.ranges().data(), static_cast<std::size_t>(list.stride()),
            list.images(),       list.blocks().data(), static_cast<int>(list.blocks().size()) - 1};
  }
  static kernels::Kernel kernel() {
    return {4 * h * h, 1 / h, -5.0 * 7.0 / (4.0 * M_PI * std::pow(h, 4)),
            7.0 / (4.0 * M_PI * h * h)};
  }
  kernels::Scratch scratch() { return {sums.data(), kernels::scratchStride(n)}; }
  bool scratchIsZero() const {
    return std::all_of(sums.begin(), sums.end(), [](double a) { return a == 0.0; });
  }
};

TEST(VectorEngine, EveryInstructionSetGivesTheSameDensityDerivatives) {
  RandomSet s;
  const std::size_t n = RandomSet::n;
  std::vector<double> gx0(n), gy0(n), lap0(n), gx(n), gy(n), lap(n);
  auto outputs = [](std::vector<double>& gX, std::vector<double>& gY, std::vector<double>& l) {
    return kernels::DensityOutputs{gX.data(), gY.data(), l.data(), nullptr,
                                   nullptr,   nullptr,   nullptr,  0.0};
  };
  s.tables[0].densityDerivatives(n, s.fields(), s.neighbours(), RandomSet::kernel(),
                                 outputs(gx0, gy0, lap0), s.scratch());
  double scale = 0;
  for (double g : gx0) scale = std::max(scale, std::abs(g));
  ASSERT_GT(scale, 0.01);
  for (const auto& t : s.tables) {
    t.densityDerivatives(n, s.fields(), s.neighbours(), RandomSet::kernel(), outputs(gx, gy, lap),
                         s.scratch());
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(gx[i], gx0[i], 1e-12 * scale) << t.isa << " particle " << i;
      EXPECT_NEAR(lap[i], lap0[i], 1e-12 * std::abs(lap0[i]) + 1e-12) << t.isa;
    }
  }
  EXPECT_TRUE(s.scratchIsZero()) << "the scratch is left zero for the next pass";
  EXPECT_STREQ(kernels::best().isa, s.tables.back().isa);
}

// The moved particles' density pass with the fit's moments (laplacian_fit.hpp), each
// instruction set against the baseline's.
std::vector<double> fitMoments(RandomSet& s, const kernels::Table& t) {
  const std::size_t n = RandomSet::n;
  const double G = RandomSet::kernel().G;
  std::vector<double> gx(n), gy(n), lap(n), out(fit::momentCount * n);
  const kernels::LaplacianFit fit{-G, 8 * G, out.data()};
  const kernels::DensityOutputs o{gx.data(), gy.data(), lap.data(), nullptr, nullptr,
                                  nullptr,   nullptr,   4.0,        &fit};
  t.densityDerivatives(n, s.fields(), s.neighbours(), RandomSet::kernel(), o, s.scratch());
  return out;
}

TEST(VectorEngine, EveryInstructionSetGivesTheSameLaplacianFit) {
  RandomSet s;
  const std::vector<double> base = fitMoments(s, s.tables[0]);
  double scale = 0;
  for (double a : base) scale = std::max(scale, std::abs(a));
  ASSERT_GT(scale, 0.0);
  ASSERT_TRUE(std::all_of(base.begin(), base.end(), [](double a) { return std::isfinite(a); }));
  for (const auto& t : s.tables) {
    const std::vector<double> w = fitMoments(s, t);
    // The same sums in other orders.
    for (std::size_t k = 0; k < w.size(); ++k)
      ASSERT_NEAR(w[k], base[k], 1e-13 * scale)
          << t.isa << " moment " << k % fit::momentCount << ", particle " << k / fit::momentCount;
  }
  EXPECT_TRUE(s.scratchIsZero());
}

// The rates pass of each instruction set against the baseline one, with the Eulerian default's
// terms (the ALE velocity -u with u~, the sixth-order filter's three kernels, Antuono's diffusion)
// and with the moved particles' (their own viscous normalisation, Molteni-Colagrossi's
// diffusion, a shifting velocity): on a machine with AVX-512 the runs use only its kernels.
TEST(VectorEngine, EveryInstructionSetGivesTheSameRates) {
  RandomSet s;
  const std::size_t n = RandomSet::n;
  std::vector<double> gX(n), gY(n), b(3 * n), su(n), sv(n), tu(n), tv(n);
  for (std::size_t i = 0; i < n; ++i) {
    gX[i] = 0.06 * std::cos(6.0 * s.x[i]) * std::cos(4.0 * s.y[i]);
    gY[i] = -0.04 * std::sin(6.0 * s.x[i]) * std::sin(4.0 * s.y[i]);
    su[i] = 0.01 * std::sin(4.0 * s.y[i]);
    sv[i] = 0.01 * std::cos(3.0 * s.x[i]);
    tu[i] = 0.98 * s.u[i];
    tv[i] = 0.98 * s.v[i];
  }
  const double G = RandomSet::kernel().G;
  kernels::RateTerms eulerian{true,      true,      true,      true,     DensityDiffusion::Antuono,
                              1.0,       -0.3 * G,  0.4 * G,   -0.1 * G, 0.01,
                              -1.0,      gX.data(), gY.data(), nullptr,  su.data(),
                              sv.data(), tu.data(), tv.data(), 0.0};
  // Moved particles: the fit's viscous term and the filter's sums less the fitted quadratic's.
  const std::vector<double> moments = fitMoments(s, s.tables[0]);
  kernels::RateTerms moved = eulerian;
  moved.diffusion = DensityDiffusion::MolteniColagrossi;
  moved.viscousQuarter = 0;
  moved.tildeU = moved.tildeV = nullptr;
  moved.latticeTrace = 4.0;
  moved.fitMoments = moments.data();
  moved.fitH = RandomSet::h;
  moved.fitWide = -G;
  moved.fitNarrow = 8 * G;
  moved.nu = 0.01;
  for (const kernels::RateTerms& terms : {eulerian, moved}) {
    std::vector<std::vector<double>> base;
    for (const auto& t : s.tables) {
      std::vector<std::vector<double>> out(5, std::vector<double>(n));
      std::vector<std::uint64_t> pairs(n);
      t.rates(n, s.fields(), s.neighbours(), RandomSet::kernel(), terms,
              kernels::Rates{out[0].data(), out[1].data(), out[2].data(), out[3].data(),
                             out[4].data(), pairs.data()},
              s.scratch());
      EXPECT_TRUE(s.scratchIsZero()) << t.isa;
      if (base.empty()) {
        base = out;
        continue;
      }
      for (std::size_t k = 0; k < out.size(); ++k) {
        double scale = 0, diff = 0;
        for (std::size_t i = 0; i < n; ++i) {
          scale = std::max(scale, std::abs(base[k][i]));
          diff = std::max(diff, std::abs(out[k][i] - base[k][i]));
        }
        ASSERT_GT(scale, 1e-3) << "rate " << k << " is not trivial";
        // The same sums in other orders: measured up to 1.2e-15 of each rate's largest, and
        // with the fit 1.1e-13 (it solves each particle's moments, which on points at random
        // are far from a lattice's and amplify the sums' round-off).
        const double tolerance = terms.fitMoments ? 1e-11 : 1e-13;
        EXPECT_LT(diff, tolerance * scale) << t.isa << " rate " << k << " (rho, u, v, x, y)";
      }
    }
  }
}

// Particle i's neighbours as the list holds them: every index of its ranges with its range's
// periodic image.
std::multimap<std::int32_t, std::int32_t> held(const NeighbourList& list, std::size_t i) {
  std::multimap<std::int32_t, std::int32_t> out;
  const auto* r = &list.ranges()[3 * static_cast<std::size_t>(list.stride()) * i];
  for (std::int32_t k = 0; k < list.count()[i]; ++k)
    for (std::int32_t j = r[3 * k]; j < r[3 * k + 1]; ++j) out.emplace(j, r[3 * k + 2]);
  return out;
}

// A window adds into its particles' slots one after another; slots whose addresses agree in the
// low 12 bits make each load wait for the store before it (half the speed at 64^2 and 128^2,
// bench/). So: at least n apart, and at page offsets a cache line or more apart, for the studies'
// power-of-two sizes and others.
TEST(PairKernels, ScratchSlotsLieAtPageOffsetsACacheLineApart) {
  for (std::size_t n : {16u, 576u, 4096u, 10000u, 16384u, 40000u, 65536u, 160000u}) {
    const std::size_t stride = kernels::scratchStride(n);
    EXPECT_GE(stride, n);
    EXPECT_LT(stride, n + 512 + 40) << "a page and a bit at most, per slot";
    std::vector<std::size_t> offsets;
    for (int k = 0; k < kernels::scratchSlots; ++k) offsets.push_back(k * stride * 8 % 4096);
    std::sort(offsets.begin(), offsets.end());
    for (std::size_t k = 0; k < offsets.size(); ++k) {
      const std::size_t next = k + 1 < offsets.size() ? offsets[k + 1] : offsets[0] + 4096;
      EXPECT_GE(next - offsets[k], 64u)
          << "n = " << n << ", offsets " << offsets[k] << ", " << next;
    }
  }
}

TEST(NeighbourList, HoldsEveryPairWithinTheRadiusOnceUntilAParticleMovesHalfTheSkin) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::size_t n = 500;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = uni(rng);
    y[i] = uni(rng);
  }
  // 0.5 reaches across the square: each particle still once (the nearest image).
  for (const double radius : {0.1, 0.5}) {
    const double skin = 0.02;
    NeighbourList list(radius, skin);
    EXPECT_TRUE(list.due(x, y));
    const std::vector<std::int32_t> order = list.sort(x, y);
    std::vector<double> xs(n), ys(n);
    for (std::size_t k = 0; k < n; ++k) {
      xs[k] = x[static_cast<std::size_t>(order[k])];
      ys[k] = y[static_cast<std::size_t>(order[k])];
    }
    EXPECT_EQ(std::set<std::int32_t>(order.begin(), order.end()).size(), n) << "a permutation";
    list.build(xs, ys);
    EXPECT_FALSE(list.due(xs, ys));
    const std::vector<double> xs0 = xs, ys0 = ys;
    if (list.images()) {
      // Each range is one thin row's particles, in x order, within reach in x of the particle
      // at the range's image; and the ranges hug the disk of radius + skin: they hold a fraction
      // more than it (the rows' corners), where whole cells held a third more.
      const double reach = radius + skin;
      std::size_t listed = 0, inReach = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const auto* r = &list.ranges()[3 * static_cast<std::size_t>(list.stride()) * i];
        for (std::int32_t k = 0; k < list.count()[i]; ++k) {
          const int ox = r[3 * k + 2] % 3 - 1;
          double yMin = 1, yMax = 0;
          for (std::int32_t j = r[3 * k]; j < r[3 * k + 1]; ++j) {
            const auto sj = static_cast<std::size_t>(j);
            if (j > r[3 * k]) {
              ASSERT_LE(xs0[sj - 1], xs0[sj]) << "particle " << i;
            }
            EXPECT_LE(std::abs(xs0[i] - (xs0[sj] + ox)), reach) << i << " " << j;
            yMin = std::min(yMin, ys0[sj]);
            yMax = std::max(yMax, ys0[sj]);
          }
          EXPECT_LT(yMax - yMin, reach / 2) << "particle " << i << " range " << k;
          listed += static_cast<std::size_t>(r[3 * k + 1] - r[3 * k]);
        }
        for (std::size_t j = 0; j < n; ++j) {
          const double dx = periodicDelta(xs0[i] - xs0[j]), dy = periodicDelta(ys0[i] - ys0[j]);
          inReach += dx * dx + dy * dy <= reach * reach ? 1 : 0;
        }
      }
      EXPECT_LT(static_cast<double>(listed), 1.25 * static_cast<double>(inReach));
      // The half-pair passes take the even blocks at once, then the odd ones: each pair they
      // visit (to a later index; across the seam in y, an earlier one) must lie in the visiting
      // particle's block or the next, so that no two blocks of a phase add into one particle.
      const std::vector<std::int32_t>& blocks = list.blocks();
      const int nb = static_cast<int>(blocks.size()) - 1;
      ASSERT_EQ(nb, 8) << "rows a third of 0.12 high, blocks of three rows, a multiple of 4";
      auto blockOf = [&blocks](std::int32_t j) {
        return static_cast<int>(std::upper_bound(blocks.begin(), blocks.end(), j) -
                                blocks.begin()) -
               1;
      };
      for (std::size_t i = 0; i < n; ++i) {
        const auto self = static_cast<std::int32_t>(i);
        const auto* r = &list.ranges()[3 * static_cast<std::size_t>(list.stride()) * i];
        for (std::int32_t k = 0; k < list.count()[i]; ++k)
          for (std::int32_t j = r[3 * k]; j < r[3 * k + 1]; ++j)
            if (r[3 * k + 2] / 3 != 1 ? j < self : j > self) {
              ASSERT_LE((blockOf(j) - blockOf(self) + nb) % nb, 1) << i << " " << j;
            }
      }
    }
    // Every particle moves 0.45 skin: the list still holds every pair within the radius.
    for (std::size_t i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * uni(rng);
      xs[i] = std::fmod(xs[i] + 0.45 * skin * std::cos(a) + 1.0, 1.0);
      ys[i] = std::fmod(ys[i] + 0.45 * skin * std::sin(a) + 1.0, 1.0);
    }
    EXPECT_FALSE(list.due(xs, ys));
    // The moved positions as a solver keeps them between builds: not wrapped into the square.
    for (std::size_t i = 0; i < n; ++i) {
      xs[i] = xs0[i] + periodicDelta(xs[i] - xs0[i]);
      ys[i] = ys0[i] + periodicDelta(ys[i] - ys0[i]);
    }
    EXPECT_EQ(list.images(), radius < 0.3)
        << "one image per range unless the disk spans the square";
    std::size_t within = 0, listed = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::multimap<std::int32_t, std::int32_t> h = held(list, i);
      listed += h.size();
      for (const auto& [j, image] : h)
        ASSERT_EQ(h.count(j), 1u) << "particle " << i << " holds " << j;
      for (std::size_t j = 0; j < n; ++j) {
        const double dx = periodicDelta(xs[i] - xs[j]), dy = periodicDelta(ys[i] - ys[j]);
        if (j != i && dx * dx + dy * dy < radius * radius) {
          ++within;
          const auto found = h.find(static_cast<std::int32_t>(j));
          ASSERT_NE(found, h.end()) << i << " " << j;
          if (list.images()) {
            const int ox = found->second % 3 - 1, oy = found->second / 3 - 1;
            EXPECT_NEAR(xs[i] - (xs[j] + ox), dx, 1e-12) << i << " " << j;
            EXPECT_NEAR(ys[i] - (ys[j] + oy), dy, 1e-12) << i << " " << j;
          }
        }
      }
    }
    if (radius == 0.1) {
      // The ranges hold more than the disk of radius + skin (0.0452 of the square), not the
      // whole square.
      EXPECT_GT(static_cast<double>(listed), 1.0 * static_cast<double>(within));
      EXPECT_LT(static_cast<double>(listed), 0.2 * static_cast<double>(n * n));
    }
    xs[7] = std::fmod(xs[7] + 1.0 * skin, 1.0);  // 0.55 to 1.45 skin from where it was built
    EXPECT_TRUE(list.due(xs, ys)) << "one particle past half the skin rebuilds";
  }
}

}  // namespace
}  // namespace wctgv::sph
