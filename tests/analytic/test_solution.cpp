#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "support/expect_error.hpp"

namespace wctgv::analytic {
namespace {

Solution make(double eps, double nu, ViscousForm form = ViscousForm::D,
              InitialState state = InitialState::WeaklyCompressible) {
  return Solution(Parameters{eps, nu, form, state});
}

void expectRelative(double expected, double actual, double tol, const char* what) {
  if (expected == 0.0)
    EXPECT_NEAR(actual, 0.0, tol) << what;
  else
    EXPECT_NEAR(actual / expected, 1.0, tol)
        << what << ": expected " << expected << " got " << actual;
}

struct ReferenceRow {
  ViscousForm form;
  double t, x, y, u, v, p, rho, omega;
};

// docs/solution.md, "Reference values (eps = 0.01, nu = 0.01)".
const ReferenceRow kReference[] = {
    {ViscousForm::D, 0.0, 0.1, 0.2, 1.814095796023e-01, -7.695257892855e-01, -1.252834248053e-01,
     9.987471657519e-01, 7.021256107789e+00},
    {ViscousForm::D, 0.0, 0.5, 0.5, 0.0, 0.0, 5.009407894737e-01, 1.005009407895e+00, 0.0},
    {ViscousForm::D, 0.25, 0.1, 0.2, 1.490100377654e-01, -6.316292708896e-01, -8.435512773902e-02,
     9.991564487226e-01, 5.764482304708e+00},
    {ViscousForm::N, 0.25, 0.1, 0.2, 1.490100377654e-01, -6.316292708896e-01, -8.437575125452e-02,
     9.991562424875e-01, 5.764482304708e+00},
    {ViscousForm::K, 0.0, 0.1, 0.2, 1.814095796023e-01, -7.695257892855e-01, -1.252658627685e-01,
     9.987473413723e-01, 7.021256107789e+00},
};

TEST(Solution, MatchesReferenceTable) {
  for (const auto& row : kReference) {
    const PointValues r = make(0.01, 0.01, row.form).at(row.x, row.y, row.t);
    SCOPED_TRACE(std::string("form ") + toString(row.form) + " t " + std::to_string(row.t));
    // The table has 13 significant digits, so 1e-12 relative is what it can confirm.
    expectRelative(row.u, r.u, 1e-12, "u");
    expectRelative(row.v, r.v, 1e-12, "v");
    expectRelative(row.p, r.p, 1e-12, "p");
    expectRelative(row.rho, r.rho, 1e-12, "rho");
    expectRelative(row.omega, r.omega, 1e-12, "omega");
  }
}

TEST(Solution, ClassicIsTheIncompressibleVortex) {
  const double eps = 0.04, nu = 0.02, t = 0.3, x = 0.13, y = 0.71;
  const PointValues r = make(eps, nu, ViscousForm::D, InitialState::Classic).at(x, y, t);
  const double k = 2.0 * M_PI, F = std::exp(-8.0 * M_PI * M_PI * nu * t);
  EXPECT_NEAR(r.u, F * std::sin(k * x) * std::cos(k * y), 1e-15);
  EXPECT_NEAR(r.v, -F * std::cos(k * x) * std::sin(k * y), 1e-15);
  const double p = F * F * (std::cos(2 * k * x) + std::cos(2 * k * y)) / 4.0;
  EXPECT_NEAR(r.p, p, 1e-15);
  EXPECT_NEAR(r.rho, 1.0 + eps * p, 1e-15);
  EXPECT_NEAR(r.omega, 2.0 * k * F * std::sin(k * x) * std::sin(k * y), 1e-13);
}

TEST(Solution, StateEquationHoldsEverywhere) {
  const Solution s = make(0.09, 0.005, ViscousForm::N);
  for (double x : {0.0, 0.21, 0.77})
    for (double y : {0.05, 0.5, 0.93}) {
      const PointValues r = s.at(x, y, 0.4);
      EXPECT_NEAR((r.rho - 1.0) / 0.09, r.p, 1e-13);
    }
}

// Periodic trapezoidal quadrature is exact for the trigonometric polynomials of the solution
// (modes up to 4 in each direction) once it has more than 8 points a side.
template <class F>
double domainMean(const Solution& s, double t, int n, F integrand) {
  std::vector<double> xs(n);
  for (int i = 0; i < n; ++i) xs[i] = (i + 0.5) / n;
  const std::size_t count = static_cast<std::size_t>(n) * n;
  std::vector<double> u(count), v(count), p(count), rho(count);
  s.evaluateGrid(t, xs.data(), n, xs.data(), n, 0.0, 0.0,
                 {u.data(), v.data(), p.data(), rho.data(), nullptr});
  double sum = 0.0;
  for (std::size_t k = 0; k < count; ++k) sum += integrand(u[k], v[k], p[k], rho[k]);
  return sum / static_cast<double>(count);
}

TEST(Solution, PressurePerturbationHasZeroMeanSoMassIsExact) {
  for (auto form : {ViscousForm::D, ViscousForm::N, ViscousForm::K})
    for (auto state : {InitialState::WeaklyCompressible, InitialState::Classic}) {
      const Solution s = make(0.04, 0.01, form, state);
      for (double t : {0.0, 0.5}) {
        EXPECT_NEAR(domainMean(s, t, 24, [](double, double, double p, double) { return p; }), 0.0,
                    1e-14);
        EXPECT_NEAR(domainMean(s, t, 24, [](double, double, double, double r) { return r; }), 1.0,
                    1e-14);
      }
    }
}

double quadratureKineticEnergy(const Solution& s, double t) {
  const auto ke = [](double u, double v, double, double r) { return 0.5 * r * (u * u + v * v); };
  const auto mass = [](double, double, double, double r) { return r; };
  return domainMean(s, t, 32, ke) / domainMean(s, t, 32, mass);
}

TEST(Solution, KineticEnergyClosedFormAgreesWithQuadratureToSecondOrder) {
  for (auto state : {InitialState::WeaklyCompressible, InitialState::Classic}) {
    std::vector<double> gaps;
    for (double eps : {0.04, 0.01}) {
      const Solution s = make(eps, 0.01, ViscousForm::D, state);
      const double t = 0.3;
      gaps.push_back(std::abs(quadratureKineticEnergy(s, t) - s.kineticEnergy(t)));
      EXPECT_LT(gaps.back(), 0.1 * eps * s.kineticEnergy(t));
    }
    // Classic has no O(eps) velocity, so its only gap is round-off; wc's gap is O(eps^2).
    if (state == InitialState::WeaklyCompressible)
      EXPECT_GT(std::log(gaps[0] / gaps[1]) / std::log(4.0), 1.8);
    else
      EXPECT_LT(gaps[0], 1e-14);
  }
}

TEST(Solution, CentrePressureClosedFormMatchesTheField) {
  for (auto form : {ViscousForm::D, ViscousForm::N, ViscousForm::K})
    for (auto state : {InitialState::WeaklyCompressible, InitialState::Classic}) {
      const Solution s = make(0.03, 0.02, form, state);
      for (double t : {0.0, 0.2, 1.0}) EXPECT_NEAR(s.centrePressure(t), s.at(0.5, 0.5, t).p, 1e-14);
    }
  EXPECT_NEAR(make(0.01, 0.0).centrePressure(0.0), 0.5 + 0.01 * 143.0 / 1520.0, 1e-15);
}

TEST(Solution, InviscidSolutionIsSteady) {
  const Solution s = make(0.01, 0.0);
  const PointValues a = s.at(0.3, 0.6, 0.0), b = s.at(0.3, 0.6, 7.5);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.p, b.p);
}

TEST(Solution, CellAverageEqualsGaussQuadratureOverTheCell) {
  // 8-point Gauss-Legendre is exact to degree 15 polynomials; over a cell of width 1/16 the
  // highest mode (4k) is resolved far beyond round-off.
  const double gx[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                        -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                        0.7966664774136267,  0.9602898564975363};
  const double gw[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                        0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                        0.2223810344533745, 0.1012285362903763};
  const Solution s = make(0.04, 0.01, ViscousForm::N);
  const double xc = 0.34, yc = 0.81, dx = 1.0 / 16, dy = 1.0 / 12, t = 0.2;
  PointValues q{0, 0, 0, 0, 0};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) {
      const PointValues r = s.at(xc + 0.5 * dx * gx[i], yc + 0.5 * dy * gx[j], t);
      const double w = 0.25 * gw[i] * gw[j];
      q.u += w * r.u;
      q.v += w * r.v;
      q.p += w * r.p;
      q.rho += w * r.rho;
      q.omega += w * r.omega;
    }
  const PointValues a = s.cellAverage(xc, yc, dx, dy, t);
  EXPECT_NEAR(a.u, q.u, 1e-14);
  EXPECT_NEAR(a.v, q.v, 1e-14);
  EXPECT_NEAR(a.p, q.p, 1e-14);
  EXPECT_NEAR(a.rho, q.rho, 1e-14);
  EXPECT_NEAR(a.omega, q.omega, 1e-12);
  // ... and it is not the point value: the averaging must have done something.
  EXPECT_GT(std::abs(a.u - s.at(xc, yc, t).u), 1e-4);
}

TEST(Solution, VectorisedEvaluationEqualsPointEvaluation) {
  const Solution s = make(0.02, 0.01, ViscousForm::K);
  const std::vector<double> x = {0.0, 0.1, 0.25, 0.6, 0.999}, y = {0.3, 0.0, 0.9, 0.45, 0.5};
  std::vector<double> u(5), v(5), p(5), rho(5), omega(5);
  s.evaluate(0.7, x.data(), y.data(), 5, {u.data(), v.data(), p.data(), rho.data(), omega.data()});
  std::vector<double> gu(25), gomega(25);
  s.evaluateGrid(0.7, x.data(), 5, y.data(), 5, 0.0, 0.0,
                 {gu.data(), nullptr, nullptr, nullptr, gomega.data()});
  for (std::size_t k = 0; k < 5; ++k) {
    const PointValues r = s.at(x[k], y[k], 0.7);
    EXPECT_DOUBLE_EQ(u[k], r.u);
    EXPECT_DOUBLE_EQ(v[k], r.v);
    EXPECT_DOUBLE_EQ(p[k], r.p);
    EXPECT_DOUBLE_EQ(rho[k], r.rho);
    EXPECT_DOUBLE_EQ(omega[k], r.omega);
    for (std::size_t i = 0; i < 5; ++i) {
      const PointValues g = s.at(x[i], y[k], 0.7);
      EXPECT_DOUBLE_EQ(gu[k * 5 + i], g.u);
      EXPECT_DOUBLE_EQ(gomega[k * 5 + i], g.omega);
    }
  }
}

TEST(Solution, RejectsParametersOutOfRange) {
  using wctgv::testing::expectError;
  expectError<UsageError>([] { make(1.5, 0.0); },
                          "eps = Ma^2: expected a value in (0, 1), got 1.500000");
  expectError<UsageError>([] { make(0.01, -1.0); },
                          "nu = 1/Re: expected a finite value >= 0, got -1.000000");
  expectError<UsageError>([] { parseViscousForm("X", "--viscous"); },
                          "--viscous: expected viscous form D, N or K, got 'X'");
  expectError<UsageError>([] { parseInitialState("incompressible", "--init"); },
                          "--init: expected initial state wc or classic, got 'incompressible'");
}

}  // namespace
}  // namespace wctgv::analytic
