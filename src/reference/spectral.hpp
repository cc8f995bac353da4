// A numerically exact reference: the full compressible equations the analytic WC-TGV approximates,
// solved by a Fourier pseudo-spectral method on the periodic unit square.
//
// Equations (dimensionless, as analytic/wctgv_solution.hpp), with q = rho - 1 and the linear state
// equation p = q / eps:
//   q_t = -div u - div(q u)
//   D: u_t = -u.grad u + (-grad p + nu lap u) / rho                      (sonicLiquidFoam, SPH)
//   N: u_t = -u.grad u + (-grad p + nu (lap u + grad div u / 3)) / rho   (rhoPimpleFoam)
//   K: u_t = -u.grad u - grad p / rho + nu lap u
// started from the analytic state at t = 0 (wc or classic), sampled on the N x N nodes.
//
// Method: N x N grid, real-to-complex FFTW transforms planned once; derivatives and the linear
// terms in Fourier space, products on the grid; the 2/3 rule keeps |kx|, |ky| < N/3, so that the
// quadratic and cubic products (q u, rho |u|^2) are integrated without aliasing; classical RK4 at
// an acoustic Courant number, the step shortened so that whole numbers of steps reach every
// requested time. Its own error is measured, not assumed: solve() can repeat the run with 1.5x the
// modes and half the step and reports the largest difference of u, v and p (an upper bound of the
// max norm, from the coefficients).
//
// Unlike the analytic solution it has no model error: it carries the acoustic waves, the
// O(eps nu) viscous correction and all higher orders in eps. Ma up to about 0.5 (the step follows
// the sound speed 1/Ma).
#pragma once

#include <complex>
#include <memory>
#include <vector>

#include "analytic/wctgv_solution.hpp"

namespace wctgv::reference {

struct Options {
  int modes = 64;  // N, the grid points per direction (>= 12, the solution's mode 4 kept)
  // dt times the fastest linear rate (sound + flow, viscous decay); RK4 is stable up to about
  // 2.8, and 1 keeps its time error near 1e-9 (measured: docs/reference.md).
  double courant = 1.0;
};

// The state at one time as its trigonometric interpolant: the Fourier coefficients of q, u and v
// for kx in [0, K], ky in [-K, K] (K = kmax, the largest kept wavenumber), stored at
// (ky + K) * (K + 1) + kx. Values anywhere are exact trigonometric interpolation of the state.
struct Snapshot {
  double time = 0;
  double eps = 0;
  int modes = 0;  // the N it was computed with
  int kmax = 0;
  std::vector<std::complex<double>> q, u, v;

  // Values at n points (a null destination skips that field); with widths dx, dy > 0 the averages
  // over the cells centred there.
  void evaluate(const double* x, const double* y, std::size_t n, const analytic::FieldArrays& out,
                double dx = 0.0, double dy = 0.0) const;
  // The tensor grid (xs[i], ys[j]) at j * nx + i; with widths dx, dy > 0 the averages over the
  // cells centred there (mode k multiplied by sinc(pi k dx)), as analytic::Solution::evaluateGrid.
  void evaluateGrid(const double* xs, std::size_t nx, const double* ys, std::size_t ny, double dx,
                    double dy, const analytic::FieldArrays& out) const;
  // sum(rho |u|^2 / 2) / sum(rho), exact for the interpolant.
  double kineticEnergy() const;
  double centrePressure() const;  // p at (0.5, 0.5)
  // An upper bound of max |this - other| over the domain, the larger of u, v and p.
  double maxDifference(const Snapshot& other) const;
};

class Solver {
 public:
  // UsageError for parameters or options out of range.
  Solver(const analytic::Parameters& parameters, const Options& options);
  ~Solver();
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  double time() const;
  long steps() const;
  double maxTimeStep() const;
  // Steps to exactly t (>= time()). NumericalError with the time when the state stops being finite
  // or the density stops being positive.
  void advance(double t);
  Snapshot snapshot() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct Run {
  std::vector<Snapshot> snapshots;  // one per requested time
  // With the check: the largest maxDifference over the times against the run with 1.5x the modes
  // and half the step, and that run's N. Else NaN and 0.
  double selfCheck;
  int checkModes = 0;
  long steps = 0;  // of the main run
};

// The reference at each of `times` (ascending, >= 0), with the self-check when `check`.
Run solve(const analytic::Parameters& parameters, const std::vector<double>& times,
          const Options& options, bool check);

}  // namespace wctgv::reference
