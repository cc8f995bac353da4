// The viscous Laplacian of moved particles, exact for quadratic fields on any arrangement: the
// gradient and the Hessian fitted together on each particle's own neighbourhood.
//
// Each sum S_a = sum_j (f_j - f_i) phi_a V_j of five test functions phi (the renormalised
// gradient's grad_i W_ij = F d, the Laplacian's own kernel k, and F (dx^2 - dy^2) and F dx dy,
// with d = (dx, dy) = x_i - x_j) is, for f_j - f_i = c . P(d) + O(r^3) with
// P = (-dx, -dy, dx^2 / 2, dx dy, dy^2 / 2) and c = (grad f, H_xx, H_xy, H_yy), S = M c with
// M_ab = sum_j phi_a P_b V_j. So c = M^-1 S and lap f_i = c_3 + c_5, with M^-1 a particle's per
// stage from its geometry alone (the density pass), applied to the rates pass's five sums of each
// velocity component. The velocity filter (moved particles) takes the same c: its sum less the
// fitted quadratic's, so that the filter is zero on any quadratic field, as on the lattice its
// vanishing moments make it; without that its second moment off the lattice acts as a viscosity
// on the resolved flow. The anisotropic rows take F, not k:
// Richardson's k is made to have no fourth moment on the lattice, so with it those rows would be
// near zero and the fit near singular (measured: errors of 2.7 at 32^2 growing as N).
//
// Taking the gradient and the Laplacian's corrections one after the other cannot do this on a
// disordered set: the renormalised gradient's error there is O(h) H (the kernel's third moments),
// and the first moment it is multiplied by is O(1 / h), so a Laplacian "less its first moment
// times <grad f>" keeps an O(1) error (measured 6.8e-2 at 32^2 and 64^2, 0.2 dx disorder), and so
// does any anisotropy correction from a gradient of gradients. On the lattice M decouples and
// c_3 + c_5 is k's own sum over its second moment: the lattice scheme's Laplacian.
//
// Everything is `static`: the vector engine's copies are compiled for their own instruction sets.
#pragma once

#include <cmath>

#include "sph/renormalisation.hpp"

namespace wctgv::sph::fit {

// The moment sums of one particle, components in the order x..x to y..y: k's sum k d^p V_j of
// orders 1 and 2, and F's of orders 3 and 4.
struct Moments {
  double k1[2], k2[3], f3[4], f4[5];
};

// Inverts A (5 x 5, row-major) by Gaussian elimination with partial pivoting into inv; false
// where A is singular to working precision.
static inline bool invert(double (&a)[5][5], double (&inv)[5][5]) {
  int perm[5] = {0, 1, 2, 3, 4};
  for (int c = 0; c < 5; ++c) {
    int p = c;
    for (int r = c + 1; r < 5; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (!(std::abs(a[p][c]) > 1e-300)) return false;
    if (p != c) {
      for (int k = 0; k < 5; ++k) std::swap(a[p][k], a[c][k]);
      std::swap(perm[p], perm[c]);
    }
    for (int r = c + 1; r < 5; ++r) {
      const double f = a[r][c] /= a[c][c];  // L below the diagonal
      for (int k = c + 1; k < 5; ++k) a[r][k] -= f * a[c][k];
    }
  }
  for (int e = 0; e < 5; ++e) {  // column e of A^-1: L U x = P e_e
    double x[5];
    for (int r = 0; r < 5; ++r) {
      double v = perm[r] == e ? 1.0 : 0.0;
      for (int k = 0; k < r; ++k) v -= a[r][k] * x[k];
      x[r] = v;
    }
    for (int r = 4; r >= 0; --r) {
      double v = x[r];
      for (int k = r + 1; k < 5; ++k) v -= a[r][k] * x[k];
      x[r] = v / a[r][r];
    }
    for (int r = 0; r < 5; ++r) inv[r][e] = x[r];
  }
  return true;
}

// M^-1 for particle i from its moments and B (the density pass's), h the smoothing length, into
// out (25, row-major: row b gives c_b = sum_a out[5 b + a] S_a, in the order grad f, H_xx, H_xy,
// H_yy). The matrix is inverted in units of h (columns P_b / h^p, rows 4 and 5 over h^2), so
// that its entries are of one size. False where M is singular (a particle with too few
// neighbours to fit a quadratic).
static inline bool inverse(const Moments& m, const RenormalisationMatrix& b, double h,
                           double* out) {
  const double h2 = h * h, s1 = h, s2 = h2;  // column scales: P_1,2 ~ h, P_3..5 ~ h^2
  const double* k1 = m.k1;
  const double* k2 = m.k2;
  const double* f3 = m.f3;
  const double* f4 = m.f4;
  const double r = s1 / h2, q = s2 / h2;  // rows 4 and 5 over h^2
  double a[5][5] = {{b.xx * s1, b.xy * s1, 0.5 * f3[0] * s2, f3[1] * s2, 0.5 * f3[2] * s2},
                    {b.xy * s1, b.yy * s1, 0.5 * f3[1] * s2, f3[2] * s2, 0.5 * f3[3] * s2},
                    {-k1[0] * s1, -k1[1] * s1, 0.5 * k2[0] * s2, k2[1] * s2, 0.5 * k2[2] * s2},
                    {-(f3[0] - f3[2]) * r, -(f3[1] - f3[3]) * r, 0.5 * (f4[0] - f4[2]) * q,
                     (f4[1] - f4[3]) * q, 0.5 * (f4[2] - f4[4]) * q},
                    {-f3[1] * r, -f3[2] * r, 0.5 * f4[1] * q, f4[2] * q, 0.5 * f4[3] * q}};
  // A = D_r M D_c, so M^-1 = D_c A^-1 D_r.
  double inv[5][5];
  if (!invert(a, inv)) return false;
  const double dc[5] = {s1, s1, s2, s2, s2}, dr[5] = {1, 1, 1, 1 / h2, 1 / h2};
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 5; ++col) out[5 * row + col] = dc[row] * inv[row][col] * dr[col];
  return true;
}

// c = M^-1 S for the five sums S of one field.
static inline void coefficients(const double* inverse, const double* S, double* c) {
  for (int row = 0; row < 5; ++row) {
    double v = 0;
    for (int a = 0; a < 5; ++a) v += inverse[5 * row + a] * S[a];
    c[row] = v;
  }
}

}  // namespace wctgv::sph::fit
