// The errors of what a solver wrote against the analytic WC-TGV of the case's Scene (same viscous
// form and initial state), per written time. Fields are made dimensionless through the Scene's
// Scales first. The exact values are taken as the case's initial state was (cell averages or
// centre samples), so the initial state itself has zero error.
//
// Viscous runs carry the solution's own O(eps nu) model error (see analytic/wctgv_solution.hpp).
#pragma once

#include <string>
#include <vector>

#include "core/scene.hpp"
#include "metrics/fv_mesh.hpp"
#include "metrics/norms.hpp"

namespace wctgv::metrics {

struct TimeErrors {
  std::string timeName;  // the directory
  double time = 0;       // dimensionless
  Norms U, p, pMeanFree, rho, omega;
  bool hasRho = false;  // rho written by the solver (else rho, KE and mass use the state equation)
  double ke = 0, keExact = 0, keRelError = 0;                 // kinetic energy per unit mass
  double pCentre = 0, pCentreExact = 0, pCentreRelError = 0;  // at (0.5, 0.5)
  double massDrift = 0;  // sum(rho V) / sum(V) - 1: relative change of the total mass
};

// Fields of one time, dimensional, as read: U (3 per cell), p, and rho (may be empty).
struct FieldSet {
  std::vector<double> U, p, rho;
};

// InputError naming `where` when a field holds NaN or Inf (cell and component named).
TimeErrors timeErrors(const Scene& scene, const FvMesh& mesh, const FieldSet& fields, double time,
                      const std::string& timeName, const std::string& where);

// RMS over the times of the centre-pressure error relative to F^2/2: the acoustic-noise measure.
double acousticNoise(const Scene& scene, const std::vector<TimeErrors>& times);

}  // namespace wctgv::metrics
