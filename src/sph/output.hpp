// What the particle solver writes at each write time, into CASE/sph/<time>/ (the time named as
// OpenFOAM names its directories): `particles`, a raw little-endian float64 file behind a one-line
// text header, and `particles.vtp`, VTK XML PolyData (raw appended binary) that ParaView opens.
// Both dimensional, like the OpenFOAM fields beside them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "scene/scales.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {

// The directory name of a dimensional time, as OpenFOAM's `timeFormat general` names it with 12
// digits (the particle solver's times are whole numbers of its step: no round-off to hide).
std::string timeName(double dimensionalTime);

// Writes both files under dir/, the directory as a whole atomically (staged beside it, renamed).
// With `exact`, particles.vtp also carries the exact solution at each particle and the errors,
// dimensional like the rest: U_exact, p_exact, rho_exact, U_error, p_error, rho_error (error =
// solver - exact), and the mean-free p_error_meanFree (each field's particle mean removed).
void writeParticles(const std::string& dir, const Particles& p, const Scales& scales, double time,
                    const analytic::Solution* exact = nullptr);

// sphDir/particles.pvd: the ParaView collection of the written times, each a (dimensional time,
// directory name) with its particles.vtp, so ParaView opens the run as one time series. Written
// atomically; called after each write, so an interrupted run's series lists what it kept.
void writeSeries(const std::string& sphDir,
                 const std::vector<std::pair<double, std::string>>& times);

// Reads `particles` back (dimensionless): for tests and restarts. InputError on a bad file.
Particles readParticles(const std::string& file, const Scales& scales, double& time);

}  // namespace wctgv::sph
