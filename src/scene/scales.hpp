// The one mapping between the dimensionless WC-TGV and dimensional quantities (SPHERIC Test 22):
//   x* = L x,  u* = U0 u,  t* = (L/U0) t,  p* = p_ref + rho0 U0^2 p,  rho* = rho0 rho,
//   omega* = (U0/L) omega,  c0 = U0/Ma,  nu* = U0 L / Re.
// Everything inside the toolkit is dimensionless; writers and readers of OpenFOAM files, and only
// they, cross this boundary, and they do it through this struct.
#pragma once

#include <limits>

namespace wctgv {

struct Scales {
  double length = 1.0;    // L [m], side of the periodic square
  double velocity = 1.0;  // U0 [m/s], peak velocity of the vortex
  double density = 1.0;   // rho0 [kg/m^3], density of the fluid at rest
  double pRef = 0.0;      // p_ref [Pa], pressure at which rho = rho0
  double mach = 0.1;      // Ma = U0/c0, in (0, 1)
  // U0 L / nu*; inf is inviscid. 100, the value of the benchmark (SPHERIC Test 22), is what
  // `wctgv init`, `wctgv solution` and a study's scene start from.
  double reynolds = 100.0;

  // UsageError naming the first parameter out of range.
  void validate() const;

  double eps() const { return mach * mach; }
  double nu() const { return isInviscid() ? 0.0 : 1.0 / reynolds; }
  bool isInviscid() const { return reynolds == std::numeric_limits<double>::infinity(); }

  // The state equation of the weakly-compressible model, dimensionless: p = (rho - 1) / eps.
  double pressureOfDensity(double rho) const { return (rho - 1.0) / eps(); }

  double soundSpeed() const { return velocity / mach; }
  double compressibility() const { return 1.0 / (soundSpeed() * soundSpeed()); }  // psi [s^2/m^2]
  double kinematicViscosity() const { return nu() * velocity * length; }          // nu* [m^2/s]
  double dynamicViscosity() const { return density * kinematicViscosity(); }      // mu [Pa s]
  double timeScale() const { return length / velocity; }
  double pressureScale() const { return density * velocity * velocity; }

  double toTime(double t) const { return t * timeScale(); }
  double toLength(double x) const { return x * length; }
  double toVelocity(double u) const { return u * velocity; }
  double toPressure(double p) const { return pRef + p * pressureScale(); }
  double toDensity(double rho) const { return rho * density; }
  double toVorticity(double omega) const { return omega * velocity / length; }

  double fromTime(double t) const { return t / timeScale(); }
  double fromLength(double x) const { return x / length; }
  double fromVelocity(double u) const { return u / velocity; }
  double fromPressure(double p) const { return (p - pRef) / pressureScale(); }
  double fromDensity(double rho) const { return rho / density; }
  double fromVorticity(double omega) const { return omega * length / velocity; }
};

}  // namespace wctgv
