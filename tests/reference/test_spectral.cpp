#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "reference/spectral.hpp"
#include "support/expect_error.hpp"

namespace wctgv::reference {
namespace {

using testing::expectError;

using analytic::InitialState;
using analytic::Parameters;
using analytic::ViscousForm;

Parameters params(double mach, double reynolds, ViscousForm form = ViscousForm::D,
                  InitialState state = InitialState::WeaklyCompressible) {
  return Parameters{mach * mach, reynolds > 0 ? 1.0 / reynolds : 0.0, form, state};
}

Options modes(int n) {
  Options o;
  o.modes = n;
  return o;
}

// The largest |reference - analytic| of u, v and p at t over a grid of points off the nodes.
double maxAnalyticDifference(const Snapshot& s, const Parameters& p, double t) {
  const int n = 23;
  std::vector<double> xs(n);
  for (int i = 0; i < n; ++i) xs[i] = (i + 0.37) / n;
  const std::size_t m = n * n;
  std::vector<double> u(m), v(m), pr(m), ua(m), va(m), pa(m);
  s.evaluateGrid(xs.data(), n, xs.data(), n, 0, 0, {u.data(), v.data(), pr.data()});
  analytic::Solution(p).evaluateGrid(t, xs.data(), n, xs.data(), n, 0, 0,
                                     {ua.data(), va.data(), pa.data()});
  double d = 0;
  for (std::size_t c = 0; c < m; ++c)
    d = std::max({d, std::abs(u[c] - ua[c]), std::abs(v[c] - va[c]), std::abs(pr[c] - pa[c])});
  return d;
}

TEST(Spectral, TheInitialStateIsTheAnalyticOneEverywhere) {
  // The analytic state is a trigonometric polynomial of degree 4: 16 points represent it exactly,
  // so the interpolant equals it at any point, and its cell averages equal the analytic ones.
  for (InitialState state : {InitialState::WeaklyCompressible, InitialState::Classic}) {
    const Parameters p = params(0.2, 100, ViscousForm::D, state);
    const Snapshot s = Solver(p, modes(16)).snapshot();
    EXPECT_LT(maxAnalyticDifference(s, p, 0.0), 1e-13);
    const analytic::Solution a(p);
    const double x[] = {0.13, 0.71}, y[] = {0.42, 0.05};
    double u[2], rho[2], omega[2];
    s.evaluate(x, y, 2, {u, nullptr, nullptr, rho, omega}, 0.1, 0.2);
    for (int i = 0; i < 2; ++i) {
      const auto r = a.cellAverage(x[i], y[i], 0.1, 0.2, 0.0);
      EXPECT_NEAR(u[i], r.u, 1e-13);
      EXPECT_NEAR(rho[i], r.rho, 1e-15);
      EXPECT_NEAR(omega[i], r.omega, 1e-11);
    }
    EXPECT_NEAR(s.centrePressure(), a.centrePressure(0.0), 1e-13);
    EXPECT_NEAR(s.kineticEnergy(), 0.25, 1e-4);  // F^2/4 + O(eps^2)
  }
}

TEST(Spectral, PointsAndGridsGiveTheSameValues) {
  const Parameters p = params(0.1, 100);
  Solver solver(p, modes(24));
  solver.advance(0.05);
  const Snapshot s = solver.snapshot();
  const double xs[] = {0.1, 0.45, 0.8}, ys[] = {0.3, 0.95};
  double grid[6], points[6];
  s.evaluateGrid(xs, 3, ys, 2, 0.02, 0.02, {nullptr, nullptr, grid});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i)
      s.evaluate(&xs[i], &ys[j], 1, {nullptr, nullptr, &points[j * 3 + i]}, 0.02, 0.02);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(grid[k], points[k], 1e-13);
}

TEST(Spectral, MassIsConservedExactly) {
  Solver solver(params(0.3, 0, ViscousForm::D, InitialState::Classic), modes(24));
  solver.advance(0.3);
  const Snapshot s = solver.snapshot();
  // The mean of q = rho - 1 is the (0, 0) coefficient; div(rho u) has none.
  EXPECT_LT(std::abs(s.q[static_cast<std::size_t>(s.kmax) * (s.kmax + 1)]), 1e-17);
}

TEST(Spectral, ItConvergesToItselfWithModesAndStep) {
  // Mach 0.1, Re 100 to t = 0.5: 32 modes against 48 at half the step.
  const reference::Run run = solve(params(0.1, 100), {0.25, 0.5}, modes(32), true);
  EXPECT_EQ(run.checkModes, 48);
  ASSERT_EQ(run.snapshots.size(), 2u);
  EXPECT_DOUBLE_EQ(run.snapshots[1].time, 0.5);
  EXPECT_LT(run.selfCheck, 1e-7);
  // ... and the bound means something: 16 modes are visibly worse.
  const reference::Run coarse = solve(params(0.1, 100), {0.5}, modes(16), false);
  const double d = coarse.snapshots[0].maxDifference(run.snapshots[1]);
  EXPECT_GT(d, 10 * run.selfCheck);
}

// The largest |reference - analytic| of u (velocity) or p (pressure) at t.
double fieldDifference(double mach, double reynolds, double t, bool pressure) {
  const Parameters p = params(mach, reynolds);
  const Snapshot s = solve(p, {t}, modes(24), false).snapshots[0];
  const int n = 23;
  std::vector<double> xs(n);
  for (int i = 0; i < n; ++i) xs[i] = (i + 0.37) / n;
  std::vector<double> f(n * n), fa(n * n);
  analytic::FieldArrays out, outA;
  (pressure ? out.p : out.u) = f.data();
  (pressure ? outA.p : outA.u) = fa.data();
  s.evaluateGrid(xs.data(), n, xs.data(), n, 0, 0, out);
  analytic::Solution(p).evaluateGrid(t, xs.data(), n, xs.data(), n, 0, 0, outA);
  double d = 0;
  for (int c = 0; c < n * n; ++c) d = std::max(d, std::abs(f[c] - fa[c]));
  return d;
}

double machOrder(double mach, double reynolds, double t, bool pressure) {
  return std::log(fieldDifference(mach, reynolds, t, pressure) /
                  fieldDifference(0.5 * mach, reynolds, t, pressure)) /
         std::log(2.0);
}

TEST(Spectral, InviscidTheAnalyticSolutionsErrorIsOfHigherOrderInMa) {
  // Its residual is O(Ma^4): the velocity follows (measured order 4.2 from Mach 0.05 to 0.025 at
  // t = 0.5); the pressure's error is acoustic, sound radiated by the O(Ma^4) mismatch of div u
  // with the impedance 1/Ma, so O(Ma^3) (measured 2.7 there, 2.3 from 0.1 to 0.05).
  EXPECT_GE(machOrder(0.05, 0, 0.5, false), 3.5);
  EXPECT_GE(machOrder(0.05, 0, 0.5, true), 2.5);
  EXPECT_LT(fieldDifference(0.1, 0, 0.5, true), 1e-4);
}

TEST(Spectral, ViscousTheAnalyticModelErrorScalesAsMa2AndFallsWithRe) {
  // O(Ma^2) at fixed Re (measured 2.02 from Mach 0.1 to 0.05, Re 100, t = 0.2); in 1/Re it falls
  // with order 0.77 from Re 100 to 400 (0.85 to 1000), a little slower than the residual's 1.
  EXPECT_NEAR(machOrder(0.1, 100, 0.2, false), 2.0, 0.15);
  const double reOrder =
      std::log(fieldDifference(0.1, 100, 0.2, false) / fieldDifference(0.1, 400, 0.2, false)) /
      std::log(4.0);
  EXPECT_GT(reOrder, 0.7);
  EXPECT_LT(reOrder, 1.1);
}

TEST(Spectral, TheClassicStateCarriesNoiseOfOrderMa) {
  // The benchmark's headline without discretisation: the classic start's centre pressure leaves
  // the analytic one by O(Ma) of F^2/2, the wc start's by far less.
  const Parameters wc = params(0.1, 0),
                   classic = params(0.1, 0, ViscousForm::D, InitialState::Classic);
  const std::vector<double> times = {0.05, 0.1, 0.15, 0.2};
  const reference::Run a = solve(wc, times, modes(16), false),
                       b = solve(classic, times, modes(16), false);
  const analytic::Solution exact(wc);
  double wcNoise = 0, classicNoise = 0;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double pc = exact.centrePressure(times[k]);
    wcNoise = std::max(wcNoise, std::abs(a.snapshots[k].centrePressure() - pc) / 0.5);
    classicNoise = std::max(classicNoise, std::abs(b.snapshots[k].centrePressure() - pc) / 0.5);
  }
  EXPECT_GT(classicNoise, 0.003);  // of order Ma^2 / 2 ... Ma
  EXPECT_LT(wcNoise, 0.1 * classicNoise);
}

TEST(Spectral, EachViscousFormGivesItsOwnSolution) {
  // Form N's pressure differs from D's by O(eps nu) through P3's coefficient (analytic).
  const double t = 0.1;
  const Parameters d = params(0.2, 50, ViscousForm::D), n = params(0.2, 50, ViscousForm::N);
  const Snapshot sd = solve(d, {t}, modes(20), false).snapshots[0];
  const Snapshot sn = solve(n, {t}, modes(20), false).snapshots[0];
  const double analyticGap =
      std::abs(analytic::Solution(d).at(0.1, 0.2, t).p - analytic::Solution(n).at(0.1, 0.2, t).p);
  const double x = 0.1, y = 0.2;
  double pd, pn;
  sd.evaluate(&x, &y, 1, {nullptr, nullptr, &pd});
  sn.evaluate(&x, &y, 1, {nullptr, nullptr, &pn});
  EXPECT_NEAR(std::abs(pd - pn) / analyticGap, 1.0, 0.3);
}

TEST(Spectral, BadParametersAreUsageErrors) {
  expectError<UsageError>([] { Solver(params(0.1, 100), modes(8)); },
                          "--modes: expected 12 to 2048 grid points per direction, got 8");
  expectError<UsageError>([] { Solver(params(0.6, 100), modes(16)); },
                          "--mach: the reference solves Mach up to 0.5, got 0.6");
  Solver s(params(0.1, 100), modes(16));
  s.advance(0.01);
  expectError<UsageError>([&] { s.advance(0.0); }, "cannot step back from t = 0.01 to 0");
}

TEST(Spectral, ABlowUpStopsWithItsTime) {
  // Beyond RK4's stability limit (about 2.8) the acoustic modes grow without bound.
  Options o = modes(16);
  o.courant = 6.0;
  Solver s(params(0.3, 0), o);
  try {
    s.advance(5.0);
    FAIL() << "did not blow up";
  } catch (const NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("reference (16^2 modes): the state blew up near t = "),
              std::string::npos)
        << e.what();
    EXPECT_GT(e.time(), 0.0);
    EXPECT_LT(e.time(), 5.0);
  }
}

}  // namespace
}  // namespace wctgv::reference
