// The weakly-compressible Taylor–Green vortex (WC-TGV), SPHERIC Test 22.
//
// Derived by the perturbation expansion of Antuono & Marrone (2024) in eps = Ma^2:
//   M. Antuono, S. Marrone, "Weakly Compressible Approximation of the Taylor-Green Vortex
//   Solution", Studies in Applied Mathematics (2024) e12792, doi:10.1111/sapm.12792.
// docs/solution.md states the solution in full (derivation, validity); every formula below is
// that document's.
//
// Dimensionless problem on [0,1]^2, periodic, linear state equation p = (rho - 1)/eps:
//   rho_t + div(rho u) = 0,   rho (u_t + u.grad u) = -grad p + V(u)
// with the viscous form V chosen by ViscousForm (D: nu lap u; N: nu (lap u + grad div u / 3);
// K: the kinematic form u_t + u.grad u = -grad p / rho + nu lap u).
//
// With k = 2 pi, X = k x, Y = k y, F = exp(-8 pi^2 nu t):
//   u     = F U0 + eps (F^2 U2 + F^3 U3)
//   p     = F^2 P0 + eps (F^2 P2 + F^3 P3 + F^4 P4)
//   rho   = 1 + eps p
//   omega = F W0 + eps F^3 W3
//   U0 = (sX cY, -cX sY),  P0 = (c2X + c2Y)/4,  W0 = 2k sX sY
//   U2 = (nu k / 2)(s2X, s2Y)
//   U3 = ((97 sX c3Y - 221 s3X cY + 63 s3X c3Y), (221 cX s3Y - 97 c3X sY - 63 c3X s3Y)) / 3040
//   P2 = (4 pi^2 nu^2 / 3)(c2X + c2Y) for N, 0 for D and K
//   P3 = nu c_V (c3X cY - cX c3Y),  c_D = pi/10, c_N = -pi/15, c_K = pi/5
//   P4 = (31/6080)(c2X + c2Y - c4X - c4Y) + (159/1520) c2X c2Y - (1/190)(c2X c4Y + c4X c2Y)
//   W3 = (7k/3040)(54 s3X s3Y + 10 (sX s3Y + s3X sY))
// The "classic" initial state is the incompressible vortex u = F U0, p = F^2 P0, rho = 1 + eps p.
//
// Validity: the first-order solution is exact to O(eps^2) for inviscid flow (nu = 0): substituted
// in the equations it leaves continuity and momentum residuals of O(eps^2), the classic field
// O(eps). For nu > 0, U3 is the steady inviscid member of a family, which leaves a rotational
// momentum residual of O(eps nu) at F^3; continuity stays O(eps^2). Errors reported against this
// solution in viscous runs therefore carry an O(eps nu) model error. Ma << 1 is assumed.
#pragma once

#include <cstddef>

namespace wctgv::analytic {

enum class ViscousForm { D, N, K };
enum class InitialState { WeaklyCompressible, Classic };

const char* toString(ViscousForm form);
const char* toString(InitialState state);  // "wc" or "classic"
// Throw UsageError naming `what` and the valid choices when the text is not one of them.
ViscousForm parseViscousForm(const char* text, const char* what);
InitialState parseInitialState(const char* text, const char* what);

struct Parameters {
  double eps = 0.01;  // Ma^2, in (0, 1)
  double nu = 0.0;    // 1/Re, >= 0 (0: inviscid)
  ViscousForm form = ViscousForm::D;
  InitialState state = InitialState::WeaklyCompressible;
};

struct PointValues {
  double u, v, p, rho, omega;
};

// sin/cos(m k x) for the modes the solution uses, taken either at a point (width 0) or averaged
// over [x - width/2, x + width/2]. Every term of the solution is a product f(X) g(Y) of these, so
// the average over a rectangle is the product of the 1D averages: exact cell averages cost the
// same as point values. Averaging multiplies mode m by sinc(m k width / 2).
struct Harmonics {
  double s1, c1, s2, c2, s3, c3, c4;
  static Harmonics at(double x, double width = 0.0);
};

// Destination arrays for vectorised evaluation; a null pointer skips that field entirely.
struct FieldArrays {
  double* u = nullptr;
  double* v = nullptr;
  double* p = nullptr;
  double* rho = nullptr;
  double* omega = nullptr;
};

// The spatial terms of the first-order solution at a point, without their weights in F and eps
// (docs/solution.md): p = F^2 P0 + eps (F^2 P2 + F^3 P3 + F^4 P4), omega = F W0 + eps F^3 W3.
// P2 and P3 carry nu and the viscous form; U2 is a gradient, so the vorticity has no F^2 term.
// The benchmark draws these as contour plots (`wctgv solution --terms`).
struct Terms {
  double P0, P2, P3, P4, W0, W3;
};

class Solution {
 public:
  explicit Solution(const Parameters& parameters);  // UsageError on eps or nu out of range

  const Parameters& parameters() const { return params_; }

  double decay(double t) const;  // F = exp(-8 pi^2 nu t)

  PointValues at(double x, double y, double t) const;
  // The average over the cell [x -+ dx/2] x [y -+ dy/2].
  PointValues cellAverage(double x, double y, double dx, double dy, double t) const;

  // n arbitrary points (particles): two sincos per point, all else by multiple-angle identities.
  void evaluate(double t, const double* x, const double* y, std::size_t n,
                const FieldArrays& out) const;
  // The tensor grid (xs[i], ys[j]) written at j * nx + i, with optional cell averaging over
  // widths (dx, dy): trigonometry costs O(nx + ny), not O(nx ny).
  void evaluateGrid(double t, const double* xs, std::size_t nx, const double* ys, std::size_t ny,
                    double dx, double dy, const FieldArrays& out) const;

  // The terms at (x, y): the same for both initial states (the classic one keeps P0 and W0).
  Terms terms(double x, double y) const;

  // Closed forms.
  // Kinetic energy per unit mass sum(rho |u|^2 / 2) / sum(rho) = F^2 / 4 + O(eps^2), both states.
  double kineticEnergy(double t) const;
  // p at the centre (0.5, 0.5): F^2/2 + eps (F^2 P2(centre) + F^4 143/1520) for wc, F^2/2 classic.
  double centrePressure(double t) const;

 private:
  // The time-dependent weights of each spatial term at one time.
  struct Weights {
    double u0, u2, u3;   // on U0, U2/(nu k/2), U3
    double pc2, p3, p4;  // on (c2X + c2Y), (c3X cY - cX c3Y), P4
    double w0, w3;       // on sX sY, W3/(7k/3040)
    double eps;
  };
  Weights weights(double t) const;
  static PointValues combine(const Weights& w, const Harmonics& hx, const Harmonics& hy);

  Parameters params_;
};

}  // namespace wctgv::analytic
