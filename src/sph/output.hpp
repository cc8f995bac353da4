// What the particle solver writes at each write time, into CASE/sph/<time>/ (the time named as
// OpenFOAM names its directories): `particles`, a raw little-endian float64 file behind a one-line
// text header, and `particles.vtp`, VTK XML PolyData (raw appended binary) that ParaView opens.
// Both dimensional, like the OpenFOAM fields beside them.
#pragma once

#include <string>

#include "scene/scales.hpp"
#include "sph/solver.hpp"

namespace wctgv::sph {

// The directory name of a dimensional time, as OpenFOAM's `timeFormat general; timePrecision 12`.
std::string timeName(double dimensionalTime);

// Writes both files under dir/, the directory as a whole atomically (staged beside it, renamed).
void writeParticles(const std::string& dir, const Particles& p, const Scales& scales, double time);

// Reads `particles` back (dimensionless): for tests and restarts. InputError on a bad file.
Particles readParticles(const std::string& file, const Scales& scales, double& time);

}  // namespace wctgv::sph
