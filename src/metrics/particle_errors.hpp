// The one particle measurement: the built-in SPH's particles and another code's files
// (particles/) are measured by the same function, so that both are judged alike and against the
// same exact solution as the mesh solvers (metrics/case_errors.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "metrics/case_errors.hpp"
#include "metrics/exact.hpp"
#include "particles/fields.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {

// Particles as the measure sees them, dimensionless: positions on the unit torus, the fields,
// and the volume each particle stands for (the weight of every norm).
struct ParticleSamples {
  std::vector<double> x, y, u, v, p, rho, volume;
  // The code's smoothing length, where it gives one: the width of the measure's kernel (the
  // centre pressure). 0: none given, kCentreHOverDx dx.
  double h = 0;
  std::size_t size() const { return x.size(); }
};

// The centre pressure's kernel width, in particle spacings, for particles that carry no smoothing
// length: the measure's own, whatever a solver's settings (the built-in SPH's default h/dx too,
// so that files without one measure as before).
constexpr double kCentreHOverDx = 2.5;

// Another code's fields as samples: scaled back through the scene's Scales when `dimensional`;
// p from rho by the state equation where the file has only rho, rho from p where it has only p;
// volumes m / rho, else the file's volume, else the domain shared equally; h the mean of the
// file's smoothing lengths where it has them. Positions are wrapped onto the torus; `wrapped`
// counts those that were outside it.
ParticleSamples particleSamples(const Scene& scene, const particles::Resolved& fields,
                                bool dimensional, std::size_t& wrapped);

// Every metric of one time: the norms weighted by the volumes, the kinetic energy, the
// vorticity from a cubic least-squares fit (particle_vorticity.hpp), and
// the centre pressure. `exact` gives the solution measured against.
TimeErrors particleErrors(const Scene& scene, const Exact& exact, const ParticleSamples& particles,
                          double time, const std::string& timeName);

// p at the centre (0.5, 0.5): the exact value plus the Shepard interpolation of the particles'
// errors over the Wendland kernel's support (h = particles.h, else kCentreHOverDx dx). The exact
// field is evaluated at the particles of the support alone, so that it is cheap at every time step.
double particleCentrePressure(const Scene& scene, const Exact& exact,
                              const ParticleSamples& particles, double time);

}  // namespace wctgv::metrics
