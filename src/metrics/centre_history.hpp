// The centre pressure at every time step, the benchmark's figure at full time resolution: the
// written times sample its acoustic ringing below the Nyquist rate (period 0.05 at Mach 0.1,
// writes every 0.02), so the noise is measured from this history where a solver has one.
//
// CASE/postProcessing/<results dir>/centre.csv: "time,pCentre,pMean,pCentreExact", a row per
// time step from t = 0, dimensionless as errors.csv. pCentre is the solver's centre value by the
// operator errors.csv's pCentre uses (the mesh's least-squares fit, the particles' Shepard
// interpolation of the errors); pCentreExact the exact field through the same operator; pMean
// the volume-weighted domain mean of the solver's p.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foam/centre_probes.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/exact.hpp"
#include "metrics/particle_errors.hpp"
#include "reference/spectral.hpp"
#include "scene/scene.hpp"

namespace wctgv::metrics {

struct CentreRow {
  double time = 0, pCentre = 0, pMean = 0, pCentreExact = 0;
};
using CentreHistory = std::vector<CentreRow>;

std::string centreCsv(const CentreHistory& history);
// The file as centreCsv wrote it; InputError naming the file and line for another header, a row
// of another length or a value that is not a number.
CentreHistory readCentreCsv(const std::string& path);
// DIR/centre.csv read, none when there is no such file: a run's history, kept when its written
// times are measured again.
std::optional<CentreHistory> readCentreHistory(const std::string& dir);

// The centre error relative to F^2/2 (F the viscous decay), as the noise measures it; with
// `meanFree`, of the error with both domain means removed (the exact one from exact.meanPressure).
double centreError(const Scene& scene, const Exact& exact, const CentreRow& row, bool meanFree);
// The time-RMS of centreError over [0, T] by the trapezoidal rule: the acoustic noise of a
// history. NaN for fewer than two rows.
double historyNoise(const Scene& scene, const Exact& exact, const CentreHistory& history,
                    bool meanFree = false);

// A particle solver's row: particleCentrePressure, the volume-weighted mean of p, and the exact
// centre value (the operator is exact on the exact field).
CentreRow particleRow(const Scene& scene, const Exact& exact, const ParticleSamples& particles,
                      double time);

// The spectral solution's rows: its own state stepped to each of `times` (ascending from 0) as
// reference::solve steps it (the span between two times in equal steps of at most its largest),
// the point value at the centre and the k = 0 mode at every step; the exact centre value as the
// operator's (a point value too).
CentreHistory referenceHistory(const analytic::Parameters& parameters,
                               const reference::Options& options, const std::vector<double>& times,
                               const Exact& exact);

// A mesh solver's rows from OpenFOAM's function objects (foam/centre_probes.hpp), after
// `initial` (t = 0, from 0/, which the function objects do not write). InputError naming the
// file when the probes are not at the stencil's cells or the two files' steps differ.
CentreHistory probeHistory(const Scene& scene, const Exact& exact, const CentreStencil& stencil,
                           const foam::CentreFiles& files, const CentreRow& initial);
// A written time's row: the fitted centre value of p (dimensionless, every cell), its volume mean.
CentreRow meshRow(const Scene& scene, const Exact& exact, const CentreStencil& stencil,
                  const FvMesh& mesh, const std::vector<double>& p, double time);

}  // namespace wctgv::metrics
