#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "cli/sph.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "sph/cell_list.hpp"
#include "sph/kernel.hpp"
#include "sph/output.hpp"
#include "sph/solver.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::sph {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

TEST(WendlandC2, IntegratesToOneAndItsGradientIsItsDerivative) {
  const WendlandC2 w(0.1);
  // Radial quadrature of 2 pi r W(r) over [0, 2h] (midpoint rule, 20000 intervals).
  double integral = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double r = (k + 0.5) * w.radius() / n;
    integral += 2.0 * M_PI * r * w.value(r) * w.radius() / n;
  }
  EXPECT_NEAR(integral, 1.0, 1e-8);
  EXPECT_EQ(w.value(0.2), 0.0);
  EXPECT_EQ(w.gradientOverR(0.25), 0.0);
  for (double r : {0.01, 0.05, 0.13, 0.19}) {
    const double e = 1e-7;
    EXPECT_NEAR(w.gradientOverR(r) * r, (w.value(r + e) - w.value(r - e)) / (2 * e),
                1e-5 * w.value(0));
  }
}

TEST(WendlandC2, LatticeSumsAreConsistent) {
  // On the N x N lattice with h = 2 dx: sum W V = 1 and sum r_ji (x) grad W V = I to 0.1%,
  // sum grad W V = 0 to round-off.
  const int N = 40;
  const double dx = 1.0 / N;
  const WendlandC2 w(2 * dx);
  double sum = 0, bxx = 0, bxy = 0, gx = 0;
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < N; ++i) {
      const double ddx = periodicDelta(0.5 * dx - (i + 0.5) * dx);
      const double ddy = periodicDelta(0.5 * dx - (j + 0.5) * dx);
      const double r = std::hypot(ddx, ddy);
      sum += w.value(r) * dx * dx;
      const double f = w.gradientOverR(r) * dx * dx;
      bxx -= ddx * ddx * f;
      bxy -= ddx * ddy * f;
      gx += ddx * f;
    }
  EXPECT_NEAR(sum, 1.0, 2e-3);
  EXPECT_NEAR(bxx, 1.0, 2e-3);
  EXPECT_NEAR(bxy, 0.0, 1e-14);
  EXPECT_NEAR(gx, 0.0, 1e-12);
}

TEST(CellList, NeighboursOnTheTorusEqualBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  const std::size_t n = 600;
  std::vector<double> x(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = uni(rng);
    y[i] = uni(rng);
  }
  const double radius = 0.09;
  CellList cells(radius);
  cells.build(x, y);
  for (std::size_t i = 0; i < n; i += 7) {
    std::set<std::size_t> brute, listed;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && std::hypot(periodicDelta(x[i] - x[j]), periodicDelta(y[i] - y[j])) < radius)
        brute.insert(j);
    int around[9];
    cells.neighbourCells(cells.cellOf(x[i], y[i]), around);
    for (int k = 0; k < 9; ++k)
      for (auto b = cells.start(around[k]); b < cells.start(around[k] + 1); ++b) {
        const auto j = static_cast<std::size_t>(cells.order()[static_cast<std::size_t>(b)]);
        if (j != i && std::hypot(periodicDelta(x[i] - x[j]), periodicDelta(y[i] - y[j])) < radius)
          listed.insert(j);
      }
    EXPECT_EQ(listed, brute) << "particle " << i;
  }
}

Scene scene(int n, double reynolds) {
  Scene s;
  s.cells = n;
  s.scales.mach = 0.1;
  s.scales.reynolds = reynolds;
  s.endTime = 0.5;
  s.writeInterval = 0.1;
  return s;
}

// The Lagrangian scheme (the defaults before the Eulerian set): particles that move with the
// flow and the shifting, no filter; for the tests of what the lattice's rearrangement does.
Scene lagrangian(Scene s) {
  s.sph.motion = ParticleMotion::Lagrangian;
  s.sph.filter = 0;
  s.sph.filterOrder = FilterOrder::Fourth;
  s.sph.deconvolveAdvection = false;
  return s;
}

// Scales far from 1, so that a value written in the wrong units fails.
Scene dimensionalScene() {
  Scene s = scene(8, 100);
  s.scales.length = 2.0;
  s.scales.velocity = 3.0;
  s.scales.density = 1000.0;
  return s;
}

// RMS error of du/dt at t = 0 against the inviscid Lagrangian acceleration -grad p / rho (the
// Eulerian du/dt has -u . grad u too), at the scene's particles.
double accelerationError(const Scene& s) {
  Solver solver(s);
  std::vector<double> drho, du, dv;
  solver.derivatives(drho, du, dv);
  const analytic::Solution exact(s.solutionParameters());
  const auto& p = solver.particles();
  double e2 = 0, n2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double h = 1e-6;
    const double px =
        (exact.at(p.x[i] + h, p.y[i], 0).p - exact.at(p.x[i] - h, p.y[i], 0).p) / (2 * h);
    const double ax = -px / exact.at(p.x[i], p.y[i], 0).rho;
    e2 += (du[i] - ax) * (du[i] - ax);
    n2 += ax * ax;
  }
  return std::sqrt(e2 / n2);
}

double accelerationError(int n, PressureGradient gradient = PressureGradient::Consistent) {
  Scene s = lagrangian(scene(n, std::numeric_limits<double>::infinity()));
  s.sph.delta = 0.0;
  s.sph.pressureGradient = gradient;
  return accelerationError(s);
}

TEST(Solver, SymmetricPressureGradientConvergesAtSecondOrderOnTheLattice) {
  const double coarse = accelerationError(32, PressureGradient::Symmetric);
  const double fine = accelerationError(64, PressureGradient::Symmetric);
  // Measured 1.26e-1 -> 3.31e-2 (h/dx 2.5): the kernel's O((kh)^2) smoothing error.
  EXPECT_LT(fine, 0.04);
  EXPECT_GT(std::log(coarse / fine) / std::log(2.0), 1.8) << coarse << " -> " << fine;
}

TEST(Solver, ConsistentPressureGradientConvergesAtFourthOrderOnTheLattice) {
  const double coarse = accelerationError(32), fine = accelerationError(64);
  // Measured 1.65e-2 -> 1.14e-3 (h/dx 2.5, order 3.9): the deconvolved pressure cancels the
  // O((kh)^2) term.
  EXPECT_LT(fine, 1.5e-3);
  EXPECT_GT(std::log(coarse / fine) / std::log(2.0), 3.5) << coarse << " -> " << fine;
}

// Moved particles take every normalisation on their own neighbourhood (kernels::RateTerms::
// latticeTrace): a disordered set, each particle up to 0.2 dx off its site, against the exact
// field. The viscous Laplacian: du/dt / nu with no pressure (rho = 1), no shifting, diffusion or
// filter, of u = sin 2 pi x sin 2 pi y, whose Laplacian is -8 pi^2 u. RMS error over the RMS.
// The Lagrangian preset with only the operator under test: no diffusion, shifting or filter.
Scene disorderedScene(int n, double reynolds, double disorder) {
  Scene s = scene(n, reynolds);
  s.sph = sphPreset(ParticleMotion::Lagrangian);
  s.sph.delta = 0;
  s.sph.shiftStrength = 0;
  s.sph.filter = 0;
  s.sph.disorder = disorder;
  s.sph.seed = 3;
  return s;
}

// The viscous term alone of the field (u, v)(x, y) on the disordered set (rho = 1: no pressure):
// the particles, and du/dt / nu, dv/dt / nu at each.
struct Laplacians {
  Particles p;
  std::vector<double> u, v;
};

template <class F, class G>
Laplacians disorderedLaplacians(int n, double disorder, F&& u, G&& v) {
  const Scene s = disorderedScene(n, 100, disorder);
  Solver solver(s);
  Laplacians out{solver.particles(), {}, {}};
  Particles& p = out.p;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.u[i] = u(p.x[i], p.y[i]);
    p.v[i] = v(p.x[i], p.y[i]);
    p.rho[i] = 1;
    p.m[i] = 1.0 / (n * n);
  }
  solver.setState(p);
  std::vector<double> drho;
  solver.derivatives(drho, out.u, out.v);
  const double nu = s.scales.nu();
  for (std::size_t i = 0; i < p.size(); ++i) {
    out.u[i] /= nu;
    out.v[i] /= nu;
  }
  return out;
}

double disorderedLaplacianError(int n, double disorder) {
  const Laplacians l = disorderedLaplacians(
      n, disorder,
      [](double x, double y) { return std::sin(2 * M_PI * x) * std::sin(2 * M_PI * y); },
      [](double, double) { return 0.0; });
  double e2 = 0, n2 = 0;
  for (std::size_t i = 0; i < l.p.size(); ++i) {
    const double exact = -8 * M_PI * M_PI * l.p.u[i];
    e2 += std::pow(l.u[i] - exact, 2) + std::pow(l.v[i], 2);
    n2 += exact * exact;
  }
  return std::sqrt(e2 / n2);
}

// The fit is exact for quadratic fields on any arrangement: u = a x^2 + b xy + c y^2 about the
// square's centre, on the particles whose neighbourhoods do not reach the periodic seam (the
// fit is local; the field is not periodic).
TEST(Solver, MovedParticlesViscousLaplacianIsExactForQuadratics) {
  const Laplacians l = disorderedLaplacians(
      32, 0.2,
      [](double x, double y) {  // lap u = 6
        return (x - 0.5) * (x - 0.5) + 0.5 * (x - 0.5) * (y - 0.5) + 2 * (y - 0.5) * (y - 0.5);
      },
      [](double x, double y) { return -3 * (x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5); });
  const Particles& p = l.p;
  double worst = 0;
  int inside = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.x[i] - 0.5) > 0.3 || std::abs(p.y[i] - 0.5) > 0.3) continue;
    ++inside;
    worst = std::max({worst, std::abs(l.u[i] - 6), std::abs(l.v[i] + 4)});
  }
  EXPECT_GT(inside, 300);
  // Round-off: measured 2e-13 of the Laplacians' 6 and 4, where the cubic terms of the vortex
  // leave 1e-2 (MovedParticlesOperatorsConvergeOnADisorderedSet).
  EXPECT_LT(worst, 1e-9);
}

// The inviscid acceleration -grad p / rho of the vortex's initial state on a disordered set: the
// consistent gradient of p~ = p - a lap p, lap p on the particle's own neighbourhood.
double disorderedAccelerationError(int n, double disorder) {
  return accelerationError(disorderedScene(n, std::numeric_limits<double>::infinity(), disorder));
}

TEST(Solver, MovedParticlesOperatorsConvergeOnADisorderedSet) {
  const double lattice32 = disorderedLaplacianError(32, 0),
               lattice64 = disorderedLaplacianError(64, 0);
  const double lap32 = disorderedLaplacianError(32, 0.2), lap64 = disorderedLaplacianError(64, 0.2);
  const double acc32 = disorderedAccelerationError(32, 0.2),
               acc64 = disorderedAccelerationError(64, 0.2);
  std::cout << "disordered 0.2 dx: lap u error 32^2 " << lap32 << ", 64^2 " << lap64 << " (lattice "
            << lattice32 << ", " << lattice64 << "); acceleration " << acc32 << ", " << acc64
            << "\n";
  // On the lattice Richardson's Laplacian is O((kh)^4): measured 3.6e-4, 2.6e-5.
  EXPECT_LT(lattice64, 5e-5);
  EXPECT_GT(std::log2(lattice32 / lattice64), 3.5);
  // Disordered, the fit of the gradient and the Hessian together (laplacian_fit.hpp), exact
  // for quadratics: measured 2.7e-2 -> 1.4e-2, first order (the cubic terms on an arrangement
  // with no symmetry). With the lattice's constants the error grew as N (0.44, 0.94); with the
  // first moment alone subtracted and tr B's normalisation it stayed at 6.8e-2 (docs/sph.md).
  EXPECT_LT(lap64, 0.02);
  EXPECT_GT(std::log2(lap32 / lap64), 0.75) << lap32 << " -> " << lap64;
  // The pressure gradient (exact for linear p) of p~ with lap p on the particle's own
  // neighbourhood: measured 2.0e-2 -> 5.3e-3, order 1.9 (with the lattice's constants 2.1e-2
  // -> 9.1e-3, order 1.2).
  EXPECT_LT(acc64, 7e-3);
  EXPECT_GT(std::log2(acc32 / acc64), 1.7) << acc32 << " -> " << acc64;
}

// Lagrangian particles carry their mass: each keeps the mass it started with (a solver that reset
// or rescaled them fails), and momentum is conserved to the consistency the moved particles'
// normalisations cost. Eulerian particles do not carry mass: the
// field's mass sum rho_i / N^2 is what their conservative-enough ALE continuity must keep.
TEST(Solver, MassIsCarriedAndMomentumConserved) {
  Scene s = scene(24, 100);
  s.sph = sphPreset(ParticleMotion::Lagrangian);
  s.sph.pressureGradient = PressureGradient::Symmetric;
  s.writeInterval = 0.02;
  Solver solver(s);
  Particles start = solver.particles();
  for (std::size_t i = 0; i < start.size(); ++i) start.m[i] *= 1.0 + 1e-3 * std::sin(double(i));
  solver.setState(start);
  solver.advance(0.02);
  EXPECT_GE(solver.steps(), 5);
  const auto& p = solver.particles();
  double mx = 0, my = 0, scale = 0, moved = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_EQ(p.m[i], start.m[i]) << "particle " << i;
    moved = std::max(moved, std::hypot(p.x[i] - start.x[i], p.y[i] - start.y[i]));
    mx += p.m[i] * p.u[i];
    my += p.m[i] * p.v[i];
    scale += p.m[i] * std::abs(p.u[i]);
  }
  EXPECT_GT(moved, 0.1 / s.cells) << "the particles moved";
  // Measured 1.3e-8: the viscous fit and the filter's residual, taken on each particle's own
  // neighbourhood, are not antisymmetric pair by pair (consistency bought with conservation).
  EXPECT_LT(std::abs(mx) / scale, 1e-7);
  EXPECT_LT(std::abs(my) / scale, 1e-7);

  Scene e = scene(24, std::numeric_limits<double>::infinity());  // the Eulerian defaults
  e.writeInterval = 0.1;
  Solver fixed(e);
  auto fieldMass = [](const Particles& q) {
    double m = 0;
    for (double r : q.rho) m += r;
    return m / static_cast<double>(q.size());
  };
  const double mass0 = fieldMass(fixed.particles());
  fixed.advance(0.1);
  const double drift = fieldMass(fixed.particles()) / mass0 - 1.0;
  // Measured 4.5e-7 (the density diffusion and the ALE terms are conservative only to O(h^2));
  // a continuity that lost mass would show 1e-4 and more.
  EXPECT_LT(std::abs(drift), 1e-6);
  EXPECT_GT(std::abs(drift), 0.0) << "the measure can fail";
}

TEST(Solver, KineticEnergyDecayAtRe100) {
  Scene s = scene(50, 100);
  Solver solver(s);
  solver.advance(0.5);
  const auto& p = solver.particles();
  double ke = 0, mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    ke += 0.5 * p.m[i] * (p.u[i] * p.u[i] + p.v[i] * p.v[i]);
    mass += p.m[i];
  }
  const double exact = 0.25 * std::exp(-16.0 * M_PI * M_PI * 0.01 * 0.5);
  // Measured -0.02% at 50 x 50 (h/dx 2.5; -2.6% with the scheme before, docs/sph.md).
  EXPECT_NEAR(ke / mass / exact - 1.0, 0.0, 0.005);
}

// sum(m/rho) is the particles' volume, 1 on the unit torus. Measured (32^2, Re 100, t = 0.1):
// -5.2e-4 with the standard divergence and -3.6e-5 with the renormalised one when left alone;
// below 1e-11 for both with holdVolume.
double volumeDriftAt(Continuity continuity, bool holdVolume) {
  Scene s = lagrangian(scene(32, 100));  // the lattice sheared by moving particles
  s.writeInterval = 0.1;
  s.sph.continuity = continuity;
  s.sph.holdVolume = holdVolume;
  Solver solver(s);
  solver.advance(0.1);
  const auto& p = solver.particles();
  double volume = 0;
  for (std::size_t i = 0; i < p.size(); ++i) volume += p.m[i] / p.rho[i];
  return volume - 1.0;
}

TEST(Solver, TheParticleVolumeHoldsAsTheVortexShearsTheLattice) {
  const double standard = volumeDriftAt(Continuity::Standard, false);
  const double renormalised = volumeDriftAt(Continuity::Renormalised, false);
  EXPECT_LT(standard, -3e-4);
  EXPECT_LT(std::abs(renormalised), 1e-4) << "standard: " << standard;
  EXPECT_GT(std::abs(renormalised), 1e-5) << "the drift holdVolume removes";
  EXPECT_LT(std::abs(volumeDriftAt(Continuity::Standard, true)), 1e-10);
  EXPECT_LT(std::abs(volumeDriftAt(Continuity::Renormalised, true)), 1e-10);
}

// The velocity's defect under the flow's mirror symmetry x -> 1 - x (u -> -u, v -> v), particle
// (i, j) against (N-1-i, j), relative to the velocity's norm.
double mirrorDefect(const Particles& p, int n) {
  double d = 0, norm = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::size_t>(j * n + i);
      const auto b = static_cast<std::size_t>(j * n + n - 1 - i);
      d += std::pow(p.u[a] + p.u[b], 2) + std::pow(p.v[a] - p.v[b], 2);
      norm += p.u[a] * p.u[a] + p.v[a] * p.v[a];
    }
  return std::sqrt(d / norm);
}

// Issue 23: the lattice and the initial state are mirror-symmetric, and so is every sum of the
// scheme, so only round-off breaks the symmetry. Eulerian particles do not amplify it (defect
// ~1e-15 at t = 1, the defaults); Lagrangian particles rearrange where the vortex compresses the
// lattice and amplify it to 8.5e-2 by t = 1 (scripts/sph-stability, docs/sph.md).
TEST(Solver, EulerianParticlesKeepTheMirrorSymmetryToRoundOff) {
  Scene s = scene(32, std::numeric_limits<double>::infinity());
  s.endTime = 1.0;
  s.writeInterval = 0.5;
  Solver solver(s);  // the defaults: Eulerian particles, the sixth-order filter, u~
  const std::vector<double> x0 = solver.particles().x, y0 = solver.particles().y;
  solver.advance(1.0);
  const Particles& p = solver.particles();
  EXPECT_LT(mirrorDefect(p, s.cells), 1e-10);
  EXPECT_GT(mirrorDefect(p, s.cells), 0.0) << "round-off breaks it: the measure can fail";
  for (std::size_t k = 0; k < p.size(); ++k) {
    ASSERT_EQ(p.x[k], x0[k]) << "particle " << k << " moved";
    ASSERT_EQ(p.y[k], y0[k]) << "particle " << k << " moved";
  }
}

// The velocity filter's damping rate of a shear wave u = A sin(k y) on the lattice at rest
// (inviscid, no diffusion, Eulerian: du/dt is the filter's alone; the ALE term's u . grad u and
// the pressure vanish on it), per unit time: -(du/dt) / u at the wave's crest.
double filterDamping(FilterOrder order, double beta, int wavelengthCells) {
  Scene s = scene(64, std::numeric_limits<double>::infinity());
  s.sph.motion = ParticleMotion::Eulerian;
  s.sph.delta = 0;
  s.sph.filter = beta;
  s.sph.filterOrder = order;
  Solver solver(s);
  Particles p = solver.particles();
  const double k = 2.0 * M_PI * s.cells / wavelengthCells;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.u[i] = 1e-3 * std::sin(k * p.y[i]);
    p.v[i] = 0;
    p.rho[i] = 1;
    p.m[i] = 1.0 / (s.cells * s.cells);
  }
  solver.setState(p);
  std::vector<double> drho, du, dv;
  solver.derivatives(drho, du, dv);
  std::size_t crest = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.u[i] > p.u[crest]) crest = i;
  return -du[crest] / p.u[crest];
}

// The sixth-order filter (filterOrder sixth): the lattice's k^2 and k^4 terms of its three
// Laplacians cancel, so at the same beta it damps a resolved wave (64 dx, the vortex's scale at
// 64^2) 500x less than the fourth-order one (measured 3.24e-4 against 6.36e-7 at beta 0.1), and
// the particle-scale waves as much or more (4 dx: 8.2 against 4.9; 2 dx: 15.9 against 33.2), as
// the lattice symbols computed apart give.
TEST(Solver, TheSixthOrderFilterSparesTheResolvedFlowAndDampsTheParticleScale) {
  using F = FilterOrder;
  const double resolved4 = filterDamping(F::Fourth, 0.1, 64),
               resolved6 = filterDamping(F::Sixth, 0.1, 64);
  const double short4 = filterDamping(F::Fourth, 0.1, 4), short6 = filterDamping(F::Sixth, 0.1, 4);
  const double nyquist4 = filterDamping(F::Fourth, 0.1, 2),
               nyquist6 = filterDamping(F::Sixth, 0.1, 2);
  std::cout << "filter damping per unit time at beta 0.1, fourth / sixth: wavelength 64 dx "
            << resolved4 << " / " << resolved6 << ", 4 dx " << short4 << " / " << short6
            << ", 2 dx " << nyquist4 << " / " << nyquist6 << "\n";
  for (double d : {resolved4, resolved6, short4, short6, nyquist4, nyquist6}) EXPECT_GT(d, 0.0);
  EXPECT_LT(resolved6, resolved4 / 200);
  EXPECT_GT(short6, 0.4 * short4);
  EXPECT_GT(nyquist6, 1.5 * nyquist4);
  EXPECT_LT(std::abs(filterDamping(F::Sixth, 0.0, 4)), 1e-12) << "beta 0: no filter (round-off)";
}

TEST(Solver, TheStateIsSetOnlyBeforeTheFirstStep) {
  Scene s = scene(8, 100);
  Solver solver(s);
  Particles p = solver.particles();
  p.u[5] += 1e-3;
  solver.setState(p);
  EXPECT_EQ(solver.particles().u[5], p.u[5]);
  solver.advance(0.1);
  expectError<UsageError>([&] { solver.setState(p); },
                          "sph: the state can be set only before the first step");
  Particles small = p;
  small.x.pop_back();
  Solver fresh(s);
  expectError<UsageError>([&] { fresh.setState(small); }, "sph: a state of 63 particles for 64");
}

TEST(Solver, ADensityOutsideTheBandStopsWithTimeStepAndParticle) {
  Scene s = scene(16, 100);
  s.sph.densityBand = 1e-4;  // the initial state alone has |rho - 1| ~ 5e-3
  Solver solver(s);
  const double u0 = solver.particles().u[3];
  expectError<NumericalError>([&] { solver.advance(0.1); }, "sph: t = ");
  try {
    Solver again(s);
    again.advance(0.1);
    ADD_FAILURE() << "advance did not throw";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find(", step 1, particle "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("is outside [0.9999, 1.0001]"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(solver.particles().u[3], u0) << "the last good state is kept";
  EXPECT_EQ(solver.steps(), 0);
}

TEST(Output, ParticlesRoundTripAndVtpIsWellFormed) {
  TempDir tmp;
  const Scene s = dimensionalScene();
  const Solver solver(s);
  writeParticles(tmp / "0", solver.particles(), s.scales, 0.0);
  double t = -1;
  const Particles back = readParticles(tmp / "0/particles", s.scales, t);
  EXPECT_EQ(t, 0.0);
  ASSERT_EQ(back.size(), 64u);
  for (std::size_t i = 0; i < 64; ++i) {
    EXPECT_NEAR(back.x[i], solver.particles().x[i], 1e-15);
    EXPECT_NEAR(back.u[i], solver.particles().u[i], 1e-15);
    EXPECT_NEAR(back.rho[i], solver.particles().rho[i], 1e-15);
    EXPECT_NEAR(back.m[i] / solver.particles().m[i], 1.0, 1e-15);
  }
  const std::string vtp = readFile(tmp / "0/particles.vtp");
  EXPECT_EQ(vtp.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\"", 0), 0u);
  EXPECT_NE(vtp.find("NumberOfPoints=\"64\""), std::string::npos);
  EXPECT_NE(vtp.find("</VTKFile>\n"), std::string::npos);
  expectError<InputError>(
      [&] {
        writeFileAtomic(tmp / "bad", "wctgv-sph 1 particles 64 time 0 fields\nshort");
        readParticles(tmp / "bad", s.scales, t);
      },
      "bad:1: expected 3584 bytes of data after the header, got 5");
}

// The array `name` of a particles.vtp written by writeParticles (raw appended, UInt64 sizes).
std::vector<double> vtpArray(const std::string& vtp, const std::string& name) {
  const auto tag = vtp.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  const auto at = vtp.find("offset=\"", tag) + 8;
  const std::size_t offset = std::stoul(vtp.substr(at, vtp.find('"', at) - at));
  const std::size_t base = vtp.find("<AppendedData encoding=\"raw\">\n_") + 31;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, vtp.data() + base + offset, sizeof bytes);
  std::vector<double> v(bytes / sizeof(double));
  std::memcpy(v.data(), vtp.data() + base + offset + sizeof bytes, bytes);
  return v;
}

TEST(Output, WithErrorsTheVtpCarriesTheExactSolutionAndTheErrors) {
  TempDir tmp;
  const Scene s = dimensionalScene();
  const Solver solver(s);
  Particles p = solver.particles();
  p.rho[5] += 1e-3;  // an error the arrays must show, at one particle only
  p.u[5] += 0.01;
  const double t = 0.3;
  const analytic::Solution exact(s.solutionParameters());
  writeParticles(tmp / "0", p, s.scales, t, &exact);
  const std::string vtp = readFile(tmp / "0/particles.vtp");
  const auto pe = vtpArray(vtp, "p_exact"), perr = vtpArray(vtp, "p_error"),
             pnum = vtpArray(vtp, "p"), ue = vtpArray(vtp, "U_exact"),
             uerr = vtpArray(vtp, "U_error"), mf = vtpArray(vtp, "p_error_meanFree");
  ASSERT_EQ(pe.size(), 64u);
  ASSERT_EQ(ue.size(), 3 * 64u);
  ASSERT_EQ(mf.size(), 64u);
  ASSERT_EQ(vtpArray(vtp, "rho_error").size(), 64u);
  double meanErr = 0.0;
  for (std::size_t i = 0; i < 64; ++i) {
    const analytic::PointValues v = exact.at(p.x[i], p.y[i], t);
    EXPECT_NEAR(pe[i], s.scales.toPressure(v.p), 1e-9 * 9000.0) << i;
    EXPECT_NEAR(ue[3 * i], s.scales.toVelocity(v.u), 1e-12) << i;
    EXPECT_EQ(perr[i], pnum[i] - pe[i]) << i;
    EXPECT_NEAR(uerr[3 * i], s.scales.toVelocity(p.u[i]) - ue[3 * i], 1e-12) << i;
    meanErr += perr[i] / 64.0;
  }
  // The perturbed particle: its velocity error is 0.01 U0 more than its neighbour's share.
  EXPECT_NEAR(uerr[3 * 5] - (s.scales.toVelocity(solver.particles().u[5]) - ue[3 * 5]), 0.03,
              1e-12);
  for (std::size_t i = 0; i < 64; ++i) EXPECT_NEAR(mf[i], perr[i] - meanErr, 1e-9) << i;
  // Without `exact`, none of them.
  writeParticles(tmp / "1", p, s.scales, t);
  EXPECT_EQ(readFile(tmp / "1/particles.vtp").find("_exact"), std::string::npos);
}

// TMP/c: an N^2 case at Re 100 written every 0.01 to endTime, for the sph command's tests.
Scene writeSmallCase(const TempDir& tmp, int cells, double endTime) {
  Scene s = scene(cells, 100);
  s.endTime = endTime;
  s.writeInterval = 0.01;
  foam::writeCase(tmp / "c", s, false);
  return s;
}

TEST(SphCommand, RunsTheCaseSceneAndWritesTheSameMetricsFiles) {
  TempDir tmp;
  const Scene s = writeSmallCase(tmp, 16, 0.02);
  cli::SphOptions o;
  o.casePath = tmp / "c";
  std::ostringstream out, err;
  cli::runSph(o, out, err);
  EXPECT_NE(out.str().find("sph (eulerian) 16x16 particles, h/dx 2.5, delta 0.1 (antuono)"),
            std::string::npos)
      << out.str();
  for (const char* f : {"sph/0/particles", "sph/0.01/particles.vtp", "sph/0.02/particles",
                        "postProcessing/wctgv-sph/errors.csv",
                        "postProcessing/wctgv-sph/summary.json", "postProcessing/wctgv-sph/run"})
    EXPECT_TRUE(std::filesystem::exists(tmp / ("c/" + std::string(f)))) << f;
  const std::string csv = readFile(tmp / "c/postProcessing/wctgv-sph/errors.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  // ParaView's series of every written time, with the dimensional times.
  const std::string pvd = readFile(tmp / "c/sph/particles.pvd");
  EXPECT_NE(pvd.find("<DataSet timestep=\"0\" part=\"0\" file=\"0/particles.vtp\"/>\n"
                     "<DataSet timestep=\"0.01\" part=\"0\" file=\"0.01/particles.vtp\"/>\n"
                     "<DataSet timestep=\"0.02\" part=\"0\" file=\"0.02/particles.vtp\"/>\n"
                     "</Collection>"),
            std::string::npos)
      << pvd;
  EXPECT_EQ(readFile(tmp / "c/sph/0.02/particles.vtp").find("p_error"), std::string::npos);
  o.settings["with-errors"] = "true";
  cli::runSph(o, out, err);
  EXPECT_NE(readFile(tmp / "c/sph/0.02/particles.vtp").find("Name=\"p_error\""), std::string::npos);
}

TEST(SphCommand, ShiftingAndDiffusionFlagsAreWrittenIntoTheCase) {
  TempDir tmp;
  const Scene s = writeSmallCase(tmp, 12, 0.01);
  cli::SphOptions o;
  o.casePath = tmp / "c";
  o.shifting = "off";
  o.diffusion = "molteniColagrossi";
  o.settings["engine"] = "reference";
  std::ostringstream out, err;
  // Eulerian particles (the default) do not move: shifting them is refused, the case untouched.
  const std::string dict = readFile(tmp / "c/system/wctgvDict");
  expectError<UsageError>([&] { cli::runSph(o, out, err); },
                          "--shifting: shifting moves Lagrangian particles, but " + (tmp / "c") +
                              "/system/wctgvDict has sph.motion eulerian (set motion lagrangian "
                              "in its sph block first)");
  EXPECT_EQ(readFile(tmp / "c/system/wctgvDict"), dict);
  Scene moving = s;
  moving.sph.motion = ParticleMotion::Lagrangian;
  foam::writeCase(tmp / "c", moving, true);
  cli::runSph(o, out, err);
  EXPECT_NE(out.str().find("delta 0.1 (molteniColagrossi)"), std::string::npos) << out.str();
  const Scene back = foam::readScene(tmp / "c");
  EXPECT_FALSE(back.sph.shifting);
  EXPECT_EQ(back.sph.diffusion, DensityDiffusion::MolteniColagrossi);
  EXPECT_EQ(back.sph.hOverDx, s.sph.hOverDx) << "the rest of the scene as it was";
  EXPECT_EQ(back.scales.reynolds, 100);
}

// A disordered start from the command line: written into the case, each particle within
// disorder dx of its site, the same positions for the same seed and others for another.
TEST(SphCommand, DisorderAndSeedFlagsStartOffTheLattice) {
  TempDir tmp;
  const Scene s = writeSmallCase(tmp, 12, 0.01);
  cli::SphOptions o;
  o.casePath = tmp / "c";
  o.disorder = 0.2;
  o.seed = 7;
  std::ostringstream out, err;
  cli::runSph(o, out, err);
  const Scene back = foam::readScene(tmp / "c");
  EXPECT_EQ(back.sph.disorder, 0.2);
  EXPECT_EQ(back.sph.seed, 7);
  const Particles p = Solver(back).particles();
  const double dx = 1.0 / s.cells;
  double largest = 0;
  for (int j = 0; j < s.cells; ++j)
    for (int i = 0; i < s.cells; ++i) {
      const auto k = static_cast<std::size_t>(j * s.cells + i);
      const double ox = p.x[k] - (i + 0.5) * dx, oy = p.y[k] - (j + 0.5) * dx;
      ASSERT_LE(std::max(std::abs(ox), std::abs(oy)), 0.2 * dx) << k;
      largest = std::max(largest, std::max(std::abs(ox), std::abs(oy)));
    }
  EXPECT_GT(largest, 0.15 * dx) << "uniform in [-0.2, 0.2] dx: 288 draws reach past 0.15";
  Scene other = back;
  other.sph.seed = 8;
  EXPECT_EQ(Solver(back).particles().x, p.x);
  EXPECT_NE(Solver(other).particles().x, p.x);
}

}  // namespace
}  // namespace wctgv::sph
