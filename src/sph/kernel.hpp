// The Wendland C2 kernel in 2D (Wendland 1995; as used for delta-SPH by Antuono et al. 2012):
//   W(r, h) = 7 / (4 pi h^2) (1 - q/2)^4 (2 q + 1),  q = r / h in [0, 2], zero beyond.
// dW/dr = 7 / (4 pi h^3) (-5 q) (1 - q/2)^3. It integrates to one over the plane.
#pragma once

namespace wctgv::sph {

class WendlandC2 {
 public:
  explicit WendlandC2(double h)
      : h_(h), invH_(1.0 / h), a_(7.0 / (4.0 * 3.14159265358979323846 * h * h)) {}

  double h() const { return h_; }
  double radius() const { return 2.0 * h_; }

  double value(double r) const {
    const double q = r * invH_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return a_ * t * t * t * t * (2.0 * q + 1.0);
  }
  // (1/r) dW/dr, so that grad_i W_ij = (x_i - x_j) * this: finite at r = 0.
  double gradientOverR(double r) const {
    const double q = r * invH_;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * a_ * invH_ * invH_ * t * t * t;
  }

 private:
  double h_, invH_, a_;
};

}  // namespace wctgv::sph
