// Renormalised SPH gradients (Randles & Libersky 1996; Bonet & Lok 1999): grad f_i =
// B_i^-1 sum_j (f_j - f_i) grad_i W_ij V_j with B_i = sum_j grad_i W_ij (x) r_ji, exact for linear
// fields on any particle distribution. Summed pair by pair inside a neighbour loop, so the density
// gradients of Antuono's diffusion, the continuity's divergence and the metrics' vorticity share
// one definition.
#pragma once

namespace wctgv::sph {

struct RenormalisationMatrix {
  double xx = 0, xy = 0, yx = 0, yy = 0;

  // One neighbour: grad_i W_ij V_j = (gx, gy), x_i - x_j = (dx, dy) (so r_ji = -(dx, dy)).
  void add(double gx, double gy, double dx, double dy) {
    xx -= gx * dx;
    xy -= gx * dy;
    yx -= gy * dx;
    yy -= gy * dy;
  }
  double det() const { return xx * yy - xy * yx; }
  // B^-1 (vx, vy), with B^-1 = [yy -xy; -yx xx] / det.
  void solve(double vx, double vy, double& ox, double& oy) const {
    const double d = det();
    ox = (yy * vx - xy * vy) / d;
    oy = (-yx * vx + xx * vy) / d;
  }
};

struct VelocityGradient {
  double gux = 0, guy = 0, gvx = 0, gvy = 0;  // sum u_ji (x) grad W V_j
  RenormalisationMatrix b;

  // One neighbour: velocity difference u_j - u_i, grad_i W_ij V_j = (gx, gy), x_i - x_j = (dx, dy).
  void add(double du, double dv, double gx, double gy, double dx, double dy) {
    gux += du * gx;
    guy += du * gy;
    gvx += dv * gx;
    gvy += dv * gy;
    b.add(gx, gy, dx, dy);
  }
  // tr(B^-1 G) and (B^-1 G_v)_x - (B^-1 G_u)_y.
  double divergence() const {
    return (b.yy * gux - b.xy * guy - b.yx * gvx + b.xx * gvy) / b.det();
  }
  double curl() const { return (b.yy * gvx - b.xy * gvy + b.yx * gux - b.xx * guy) / b.det(); }
};

}  // namespace wctgv::sph
