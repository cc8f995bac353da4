// The viscous Laplacian of moved particles, exact for quadratic fields on any arrangement: the
// gradient and the Hessian fitted together on each particle's own neighbourhood.
//
// Each sum S_a = sum_j (f_j - f_i) phi_a V_j of five test functions phi (the renormalised
// gradient's grad_i W_ij = F d, the Laplacian's own kernel k, and F (dx^2 - dy^2) and F dx dy,
// with d = (dx, dy) = x_i - x_j) is, for f_j - f_i = c . P(d) + O(r^3) with
// P = (-dx, -dy, r^2 / 4, (dx^2 - dy^2) / 4, dx dy) and c = (grad f, lap f, H_xx - H_yy, H_xy),
// S = M c with M_ab = sum_j phi_a P_b V_j. So c = M^-1 S: M from the particle's geometry alone
// (its moments, summed in the density pass), S the rates pass's five sums of each velocity
// component, solved where the rates pass ends. In this basis M near the lattice is B beside a
// diagonal 3 x 3 block (its off-diagonal blocks vanish there), so it is solved by its blocks
// without pivoting (the solve's share of a run 7.7%, against 12.5% by elimination with pivoting).
// The velocity filter (moved particles) takes the same c: its sum less the fitted quadratic's, so
// that the filter is zero on any quadratic field, as on the lattice its vanishing moments make it;
// without that its second moment off the lattice acts as a viscosity on the resolved flow. The
// anisotropic rows take F, not k: Richardson's k is made to have no fourth moment on the lattice,
// so with it those rows would be near zero and the fit near singular (measured: errors of 2.7 at
// 32^2 growing as N).
//
// Taking the gradient and the Laplacian's corrections one after the other cannot do this on a
// disordered set: the renormalised gradient's error there is O(h) H (the kernel's third moments),
// and the first moment it is multiplied by is O(1 / h), so a Laplacian "less its first moment
// times <grad f>" keeps an O(1) error (measured 6.8e-2 at 32^2 and 64^2, 0.2 dx disorder), and so
// does any anisotropy correction from a gradient of gradients. On the lattice M is diagonal but
// for B, and c_3 is k's own sum over its second moment: the lattice scheme's Laplacian.
//
// Everything is `static`: the vector engine's copies are compiled for their own instruction sets.
#pragma once

#include <algorithm>
#include <cmath>

#include "sph/renormalisation.hpp"

namespace wctgv::sph::fit {

// The moment sums of one particle, components in the order x..x to y..y: k's sum k d^p V_j of
// orders 1 and 2, and F's of orders 3 and 4; 14 doubles, as the density pass stores them.
struct Moments {
  double k1[2], k2[3], f3[4], f4[5];
};
constexpr int momentCount = 14;
static_assert(sizeof(Moments) == momentCount * sizeof(double));

// Solves A y = z for two right-hand sides (A 5 x 5, row-major) by its blocks: the gradient's
// 2 x 2 one P (B) and the Schur complement T - R P^-1 Q of the Hessian's 3 x 3 one T, each
// inverted by its cofactors. No pivoting (near the lattice the blocks are all but decoupled and
// T is diagonal): false where either determinant is below 1e-6 of its diagonal's product (far
// from the lattice, or singular).
static inline bool solveBlocks(const double (&a)[5][5], double (&z)[2][5]) {
  const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
  if (!(std::abs(det) > 1e-6 * std::abs(a[0][0] * a[1][1]))) return false;
  const double p00 = a[1][1] / det, p01 = -a[0][1] / det, p10 = -a[1][0] / det, p11 = a[0][0] / det;
  double x[2][3], t[3][3];  // X = P^-1 Q, and T - R X
  for (int k = 0; k < 3; ++k) {
    x[0][k] = p00 * a[0][2 + k] + p01 * a[1][2 + k];
    x[1][k] = p10 * a[0][2 + k] + p11 * a[1][2 + k];
  }
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      t[r][k] = a[2 + r][2 + k] - a[2 + r][0] * x[0][k] - a[2 + r][1] * x[1][k];
  const double c00 = t[1][1] * t[2][2] - t[1][2] * t[2][1],
               c01 = t[1][2] * t[2][0] - t[1][0] * t[2][2],
               c02 = t[1][0] * t[2][1] - t[1][1] * t[2][0];
  const double d3 = t[0][0] * c00 + t[0][1] * c01 + t[0][2] * c02;
  if (!(std::abs(d3) > 1e-6 * std::abs(t[0][0] * t[1][1] * t[2][2]))) return false;
  const double inv[3][3] = {{c00 / d3, (t[0][2] * t[2][1] - t[0][1] * t[2][2]) / d3,
                             (t[0][1] * t[1][2] - t[0][2] * t[1][1]) / d3},
                            {c01 / d3, (t[0][0] * t[2][2] - t[0][2] * t[2][0]) / d3,
                             (t[0][2] * t[1][0] - t[0][0] * t[1][2]) / d3},
                            {c02 / d3, (t[0][1] * t[2][0] - t[0][0] * t[2][1]) / d3,
                             (t[0][0] * t[1][1] - t[0][1] * t[1][0]) / d3}};
  for (int e = 0; e < 2; ++e) {
    double* v = z[e];
    const double g0 = p00 * v[0] + p01 * v[1], g1 = p10 * v[0] + p11 * v[1];  // P^-1 z_g
    double h[3];
    for (int r = 0; r < 3; ++r) h[r] = v[2 + r] - a[2 + r][0] * g0 - a[2 + r][1] * g1;
    for (int r = 0; r < 3; ++r) v[2 + r] = inv[r][0] * h[0] + inv[r][1] * h[1] + inv[r][2] * h[2];
    v[0] = g0 - x[0][0] * v[2] - x[0][1] * v[3] - x[0][2] * v[4];
    v[1] = g1 - x[1][0] * v[2] - x[1][1] * v[3] - x[1][2] * v[4];
  }
  return true;
}

// The same with partial pivoting: for the arrangements far from a lattice (a particle among
// random neighbours). False where A is singular to working precision.
static inline bool solvePivoted(double (&a)[5][5], double (&z)[2][5]) {
  for (int c = 0; c < 5; ++c) {
    int p = c;
    for (int r = c + 1; r < 5; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (!(std::abs(a[p][c]) > 1e-300)) return false;
    if (p != c) {
      for (int k = 0; k < 5; ++k) std::swap(a[p][k], a[c][k]);
      std::swap(z[0][p], z[0][c]);
      std::swap(z[1][p], z[1][c]);
    }
    for (int r = c + 1; r < 5; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c + 1; k < 5; ++k) a[r][k] -= f * a[c][k];
      z[0][r] -= f * z[0][c];
      z[1][r] -= f * z[1][c];
    }
  }
  for (int r = 4; r >= 0; --r)
    for (int e = 0; e < 2; ++e) {
      double v = z[e][r];
      for (int k = r + 1; k < 5; ++k) v -= a[r][k] * z[e][k];
      z[e][r] = v / a[r][r];
    }
  return true;
}

struct Matrix {
  double a[5][5];
};

// M, in units of h (columns P_b / h^p, rows 4 and 5 over h^2, so that its entries are of one
// size), for a particle of moments m and B.
static inline Matrix scaledMatrix(const Moments& m, const RenormalisationMatrix& b, double h) {
  const double h2 = h * h, s1 = h, s2 = h2;  // column scales: P_1,2 ~ h, P_3..5 ~ h^2
  const double* k1 = m.k1;
  const double* k2 = m.k2;
  const double* f3 = m.f3;  // xxx, xxy, xyy, yyy
  const double* f4 = m.f4;  // xxxx, xxxy, xxyy, xyyy, yyyy
  // Rows 4 and 5 over h^2: their columns 1, 2 over h, 3 to 5 as they are.
  const double r = 1 / h, s4 = 0.25 * s2;
  return {{{b.xx * s1, b.xy * s1, (f3[0] + f3[2]) * s4, (f3[0] - f3[2]) * s4, f3[1] * s2},
           {b.xy * s1, b.yy * s1, (f3[1] + f3[3]) * s4, (f3[1] - f3[3]) * s4, f3[2] * s2},
           {-k1[0] * s1, -k1[1] * s1, (k2[0] + k2[2]) * s4, (k2[0] - k2[2]) * s4, k2[1] * s2},
           {-(f3[0] - f3[2]) * r, -(f3[1] - f3[3]) * r, 0.25 * (f4[0] - f4[4]),
            0.25 * (f4[0] - 2 * f4[2] + f4[4]), f4[1] - f4[3]},
           {-f3[1] * r, -f3[2] * r, 0.25 * (f4[1] + f4[3]), 0.25 * (f4[1] - f4[3]), f4[2]}}};
}

// c = M^-1 S of two fields (u's sums su, v's sv) for a particle of moments m and B, h the
// smoothing length. False where M is singular (a particle with too few neighbours to fit a
// quadratic).
static inline bool coefficients(const Moments& m, const RenormalisationMatrix& b, double h,
                                const double* su, const double* sv, double* cu, double* cv) {
  // A = D_r M D_c: M c = S is A (D_c^-1 c) = D_r S.
  const double dr[5] = {1, 1, 1, 1 / (h * h), 1 / (h * h)}, dc[5] = {h, h, h * h, h * h, h * h};
  double z[2][5];
  for (int k = 0; k < 5; ++k) {
    z[0][k] = dr[k] * su[k];
    z[1][k] = dr[k] * sv[k];
  }
  Matrix a = scaledMatrix(m, b, h);
  if (!solveBlocks(a.a, z) && !solvePivoted(a.a, z)) return false;
  for (int k = 0; k < 5; ++k) {
    cu[k] = dc[k] * z[0][k];
    cv[k] = dc[k] * z[1][k];
  }
  return true;
}

}  // namespace wctgv::sph::fit
