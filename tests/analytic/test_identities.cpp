// The implemented fields substituted in the compressible equations they claim to solve, with
// derivatives by sixth-order central differences. The residuals must shrink with eps at the rate
// the expansion promises: O(eps^2) for wc, O(eps) for classic, O(eps nu) for viscous momentum.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic/wctgv_solution.hpp"

namespace wctgv::analytic {
namespace {

struct State {
  double u, v, p, rho;
};

class Residuals {
 public:
  explicit Residuals(const Solution& s) : s_(s) {}

  // RMS over a grid of points (offset from the symmetry lines) of the continuity residual and of
  // the momentum residual's magnitude, at time t.
  void rms(double t, double& continuity, double& momentum) const {
    const int n = 12;
    double c2 = 0.0, m2 = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double c = 0.0, mx = 0.0, my = 0.0;
        at((i + 0.37) / n, (j + 0.61) / n, t, c, mx, my);
        c2 += c * c;
        m2 += mx * mx + my * my;
      }
    continuity = std::sqrt(c2 / (n * n));
    momentum = std::sqrt(m2 / (n * n));
  }

 private:
  State q(double x, double y, double t) const {
    const PointValues r = s_.at(x, y, t);
    return {r.u, r.v, r.p, r.rho};
  }

  // d/dx, d/dy, d/dt of a functional g(State) by the sixth-order central stencil.
  template <class G>
  double d(G g, double x, double y, double t, int axis) const {
    static const double w[] = {-1.0, 9.0, -45.0, 0.0, 45.0, -9.0, 1.0};
    const double h = axis == 2 ? kHt : kH;
    double sum = 0.0;
    for (int m = -3; m <= 3; ++m) {
      if (m == 0) continue;
      const double o = m * h;
      sum += w[m + 3] * g(axis == 0 ? x + o : x, axis == 1 ? y + o : y, axis == 2 ? t + o : t);
    }
    return sum / (60.0 * h);
  }

  void at(double x, double y, double t, double& cont, double& mx, double& my) const {
    mx = my = 0.0;
    const State c = q(x, y, t);
    auto field = [this](int which) {
      return [this, which](double X, double Y, double T) {
        const State s = q(X, Y, T);
        return which == 0 ? s.u : which == 1 ? s.v : which == 2 ? s.p : s.rho;
      };
    };
    auto flux = [this](int which) {
      return [this, which](double X, double Y, double T) {
        const State s = q(X, Y, T);
        return s.rho * (which == 0 ? s.u : s.v);
      };
    };
    // First derivatives of a field, as a function of the point, for second derivatives.
    auto grad = [this, field](int which, int axis) {
      return [this, field, which, axis](double X, double Y, double T) {
        return d(field(which), X, Y, T, axis);
      };
    };
    const double ux = d(field(0), x, y, t, 0), uy = d(field(0), x, y, t, 1);
    const double vx = d(field(1), x, y, t, 0), vy = d(field(1), x, y, t, 1);
    const double px = d(field(2), x, y, t, 0), py = d(field(2), x, y, t, 1);
    const double ut = d(field(0), x, y, t, 2), vt = d(field(1), x, y, t, 2);
    const double rhot = d(field(3), x, y, t, 2);
    cont = rhot + d(flux(0), x, y, t, 0) + d(flux(1), x, y, t, 1);

    const double nu = s_.parameters().nu;
    const double lapu = d(grad(0, 0), x, y, t, 0) + d(grad(0, 1), x, y, t, 1);
    const double lapv = d(grad(1, 0), x, y, t, 0) + d(grad(1, 1), x, y, t, 1);
    const double ax = ut + c.u * ux + c.v * uy, ay = vt + c.u * vx + c.v * vy;
    switch (s_.parameters().form) {
      case ViscousForm::D:
        mx = c.rho * ax + px - nu * lapu;
        my = c.rho * ay + py - nu * lapv;
        break;
      case ViscousForm::N: {
        // grad(div u) = (u_xx + v_yx, u_xy + v_yy)
        const double gdx = d(grad(0, 0), x, y, t, 0) + d(grad(1, 1), x, y, t, 0);
        const double gdy = d(grad(0, 0), x, y, t, 1) + d(grad(1, 1), x, y, t, 1);
        mx = c.rho * ax + px - nu * (lapu + gdx / 3.0);
        my = c.rho * ay + py - nu * (lapv + gdy / 3.0);
        break;
      }
      case ViscousForm::K:
        mx = ax + px / c.rho - nu * lapu;
        my = ay + py / c.rho - nu * lapv;
        break;
    }
  }

  // h = 2e-3 puts the truncation error of mode 4 near 1e-11 and keeps round-off of the nested
  // second derivatives below 1e-9: both far under the smallest residual measured (~1e-6).
  static constexpr double kH = 2e-3;
  static constexpr double kHt = 1e-3;
  const Solution& s_;
};

void residuals(double eps, double nu, ViscousForm form, InitialState state, double& cont,
               double& mom, double t = 0.3) {
  const Solution s(Parameters{eps, nu, form, state});
  Residuals(s).rms(t, cont, mom);
}

double order(double coarse, double fine, double ratio) {
  return std::log(coarse / fine) / std::log(ratio);
}

TEST(Identities, InviscidWcLeavesSecondOrderResidualsClassicFirstOrder) {
  for (auto form : {ViscousForm::D, ViscousForm::N, ViscousForm::K}) {
    double wc1, wm1, wc2, wm2, cc1, cm1, cc2, cm2;
    residuals(0.04, 0.0, form, InitialState::WeaklyCompressible, wc1, wm1);
    residuals(0.01, 0.0, form, InitialState::WeaklyCompressible, wc2, wm2);
    residuals(0.04, 0.0, form, InitialState::Classic, cc1, cm1);
    residuals(0.01, 0.0, form, InitialState::Classic, cc2, cm2);
    SCOPED_TRACE(toString(form));
    EXPECT_GE(order(wc1, wc2, 4.0), 1.8) << "wc continuity " << wc1 << " -> " << wc2;
    EXPECT_GE(order(wm1, wm2, 4.0), 1.8) << "wc momentum " << wm1 << " -> " << wm2;
    EXPECT_NEAR(order(cc1, cc2, 4.0), 1.0, 0.15) << "classic continuity " << cc1 << " -> " << cc2;
    EXPECT_NEAR(order(cm1, cm2, 4.0), 1.0, 0.15) << "classic momentum " << cm1 << " -> " << cm2;
    // At Ma = 0.1 the weakly-compressible state is far closer to a solution than the classic.
    EXPECT_LT(wc2, 0.1 * cc2);
    EXPECT_LT(wm2, 0.1 * cm2);
  }
}

TEST(Identities, ViscousWcContinuityStaysSecondOrder) {
  for (auto form : {ViscousForm::D, ViscousForm::N, ViscousForm::K}) {
    double c1, m1, c2, m2;
    residuals(0.04, 0.01, form, InitialState::WeaklyCompressible, c1, m1);
    residuals(0.01, 0.01, form, InitialState::WeaklyCompressible, c2, m2);
    EXPECT_GE(order(c1, c2, 4.0), 1.8) << toString(form) << ": " << c1 << " -> " << c2;
  }
}

TEST(Identities, ViscousWcMomentumResidualIsOrderEpsNu) {
  for (auto form : {ViscousForm::D, ViscousForm::N, ViscousForm::K}) {
    SCOPED_TRACE(toString(form));
    // eps small enough that the O(eps^2) part is negligible beside eps nu.
    // At t = 0, where F = 1, so that the decay does not hide the scaling.
    const double eps = 1e-4;
    double c, m1, m4;
    residuals(eps, 0.01, form, InitialState::WeaklyCompressible, c, m1, 0.0);
    residuals(eps, 0.04, form, InitialState::WeaklyCompressible, c, m4, 0.0);
    // Linear in nu ...
    EXPECT_NEAR(order(m4, m1, 4.0), 1.0, 0.1) << m1 << " -> " << m4;
    // ... and linear in eps.
    double m1Fine;
    residuals(eps / 4.0, 0.01, form, InitialState::WeaklyCompressible, c, m1Fine, 0.0);
    EXPECT_NEAR(order(m1, m1Fine, 4.0), 1.0, 0.05) << m1 << " -> " << m1Fine;
    // The constant: measured 16.4 for D and N, 21.0 for K (RMS, t = 0). It is the size of
    // nu lap(U3) on the mode-3 terms, (3k)^2 |U3| ~ 355 * 0.05; a wrong U3 or P3 would leave O(eps)
    // instead and blow this bound by orders of magnitude at eps nu = 1e-6.
    EXPECT_LT(m1 / (eps * 0.01), 30.0) << m1 / (eps * 0.01);
  }
}

TEST(Identities, VorticityIsTheCurlOfTheVelocity) {
  for (auto state : {InitialState::WeaklyCompressible, InitialState::Classic}) {
    const Solution s(Parameters{0.04, 0.01, ViscousForm::N, state});
    const double h = 1e-3, t = 0.2;
    for (double x : {0.1, 0.42, 0.8})
      for (double y : {0.07, 0.55}) {
        auto c = [&](double dx, double dy) { return s.at(x + dx, y + dy, t); };
        const double vx =
            (-c(2 * h, 0).v + 8 * c(h, 0).v - 8 * c(-h, 0).v + c(-2 * h, 0).v) / (12 * h);
        const double uy =
            (-c(0, 2 * h).u + 8 * c(0, h).u - 8 * c(0, -h).u + c(0, -2 * h).u) / (12 * h);
        EXPECT_NEAR(s.at(x, y, t).omega, vx - uy, 1e-7);
      }
  }
}

}  // namespace
}  // namespace wctgv::analytic
