// The renormalised SPH velocity gradient of one particle (Randles & Libersky 1996; Bonet & Lok
// 1999): grad u_i = B_i^-1 sum_j u_ji (x) grad_i W_ij V_j with B_i = sum_j grad_i W_ij (x) r_ji,
// exact for linear velocity fields on any particle distribution. Summed pair by pair inside a
// neighbour loop, so the solver's continuity and the metrics' vorticity share one definition.
#pragma once

namespace wctgv::sph {

struct VelocityGradient {
  double gux = 0, guy = 0, gvx = 0, gvy = 0;  // sum u_ji (x) grad W V_j
  double bxx = 0, bxy = 0, byx = 0, byy = 0;  // B

  // One neighbour: velocity difference u_j - u_i, grad_i W_ij V_j = (gx, gy), x_i - x_j = (dx, dy).
  void add(double du, double dv, double gx, double gy, double dx, double dy) {
    gux += du * gx;
    guy += du * gy;
    gvx += dv * gx;
    gvy += dv * gy;
    bxx -= gx * dx;
    bxy -= gx * dy;
    byx -= gy * dx;
    byy -= gy * dy;
  }
  // With B^-1 = [byy -bxy; -byx bxx] / det: tr(B^-1 G) and (B^-1 G_v)_x - (B^-1 G_u)_y.
  double divergence() const {
    return (byy * gux - bxy * guy - byx * gvx + bxx * gvy) / (bxx * byy - bxy * byx);
  }
  double curl() const {
    return (byy * gvx - bxy * gvy + byx * gux - bxx * guy) / (bxx * byy - bxy * byx);
  }
};

}  // namespace wctgv::sph
