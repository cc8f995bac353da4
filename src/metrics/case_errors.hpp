// The errors of what a solver computed against the exact solution of its Scene (same viscous
// form and initial state: the analytic WC-TGV or the spectral reference, metrics/exact.hpp), per
// time: the same metrics for the mesh solver (cells, weighted by
// volume) and the particle solver (particles, weighted by m / rho), so the two are judged alike.
// Numeric fields are dimensionless here.
//
// Against the analytic solution viscous runs carry its own O(eps nu) model error (see
// analytic/wctgv_solution.hpp); the spectral reference has none.
#pragma once

#include <string>
#include <vector>

#include "metrics/exact.hpp"
#include "metrics/fv_mesh.hpp"
#include "metrics/norms.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {

struct TimeErrors {
  std::string timeName;  // the directory
  double time = 0;       // dimensionless
  Norms U, p, pMeanFree, rho, omega;
  bool hasRho = false;  // rho computed by the solver (else rho, KE and mass use the state equation)
  bool hasOmega = false;  // vorticity measured (Gauss gradient / renormalised SPH curl)
  double ke = 0, keExact = 0, keRelError = 0;                 // kinetic energy per unit mass
  double pCentre = 0, pCentreExact = 0, pCentreRelError = 0;  // at (0.5, 0.5)
  // The domain means of p (numeric, exact): a drift of the mean is a mass (mesh) or volume
  // (particles) error, not an acoustic one, so the centre error is also given without it.
  double pMean = 0, pMeanExact = 0;
  double pCentreMeanFreeRelError() const {
    return (pCentre - pMean - (pCentreExact - pMeanExact)) / pCentreExact;
  }
  double massDrift = 0;  // sum(rho V) / sum(V) - 1: relative change of the total mass
  // As SPH papers (and PySPH) report them: the peak speed against F, the L1 speed error relative
  // to the mean exact speed, the L1 error of p with the means removed relative to max |p_exact|.
  double maxSpeed = 0, maxSpeedExact = 0, speedL1RelMean = 0, pL1RelMax = 0;
};

// Samples of the flow at n points: u, v, p, rho (dimensionless), with weights (volumes).
struct Samples {
  std::vector<double> u, v, p, rho;
};

// The metrics common to cells and particles (particle_errors.hpp); pCentre and omega are the
// caller's.
TimeErrors compare(const Samples& numeric, const Samples& exact, const std::vector<double>& volumes,
                   double keExact);

// Fields of one time, dimensional, as read: U (3 per cell), p, and rho (may be empty).
struct FieldSet {
  std::vector<double> U, p, rho;
};

// A mesh solver's time on its cells, dimensionless: its fields (rho from the state equation where
// it wrote none), the vorticity of its own Gauss gradient, and the exact solution at the cell
// centres, averaged over the cells where the case was initialised so and the mesh is the scene's
// N x N lattice. What timeErrors measures, and what a report's contours draw.
struct CellSamples {
  Samples numeric, exact;
  std::vector<double> omega, exactOmega;
  bool averages = false;  // the exact values are cell averages
};
CellSamples cellSamples(const Scene& scene, const Exact& exact, const FvMesh& mesh,
                        const FieldSet& fields, double time);

// The mesh's centre value: p at (0.5, 0.5) from the 16 cells nearest it (foam::centreCells), a
// least-squares quadratic about the point. Cell averages (the scene's cellValue average on its
// N x N lattice) are first-order deconvolved, p_point = p_average - (h^2/24) lap p, so that
// neither the interpolation nor the averaging leaves an O(h^2) bias that would read as acoustic
// noise. The same operator takes the written fields, OpenFOAM's probes of those cells
// (centre_history.hpp) and the exact cell values, so that the error compares like with like.
struct CentreStencil {
  std::vector<std::size_t> cells;
  std::vector<double> x, y;  // the cells' centres, dimensionless
  bool averages = false;     // the cells hold averages: deconvolved, the exact values averaged
};
CentreStencil centreStencil(const Scene& scene, const FvMesh& mesh);
// `values` at the stencil's cells, in its order.
double centreValue(const Scene& scene, const CentreStencil& stencil,
                   const std::vector<double>& values);
// The exact p at time t through the same operator.
double centreExact(const Scene& scene, const CentreStencil& stencil, const Exact& exact, double t);

// The mesh solver's time. NumericalError naming `where`, the field, cell and component when a
// field holds NaN or Inf.
TimeErrors timeErrors(const Scene& scene, const Exact& exact, const FvMesh& mesh,
                      const FieldSet& fields, double time, const std::string& timeName,
                      const std::string& where);

// RMS over the times of the centre-pressure error relative to F^2/2: the acoustic-noise measure;
// with `meanFree`, of the error with each field's domain mean removed.
double acousticNoise(const Scene& scene, const std::vector<TimeErrors>& times,
                     bool meanFree = false);

}  // namespace wctgv::metrics
