// The centre pressure at every time step from OpenFOAM itself: two function objects that
// writeCase puts into every case's controlDict, and the readers of what they write.
//   centreProbes: `probes` of p at the centres of the 16 cells nearest the domain centre, cell
//     values (no interpolation): the metrics fit the same least-squares quadratic to them as to
//     a written time's field (metrics::centreFit), so the two agree to the probes' 17 digits.
//   meanPressure: `volFieldValue`, the volume average of p.
// Both write every time step; neither writes the start time, which is a written time (0/).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "foam/mesh_geometry.hpp"

namespace wctgv::foam {

constexpr const char* kCentreProbes = "centreProbes";
constexpr const char* kMeanPressure = "meanPressure";
constexpr std::size_t kCentreCells = 16;

// The kCentreCells cells whose centres are nearest (L/2, L/2), nearest first (z ignored): the
// stencil of the mesh's centre value, and where the probes are.
std::vector<std::size_t> centreCells(const MeshGeometry& geometry, double length);

// controlDict's `functions` dictionary (the keyword included) with both function objects, the
// probes at centreCells' centres, every number written to 17 digits.
std::string centreFunctions(const MeshGeometry& geometry, double length);

// A probes file (postProcessing/centreProbes/0/p): the "# Probe i (x y z)" header, then a row
// per time step: the time and one value per probe. Dimensional, as OpenFOAM wrote them.
struct ProbeSeries {
  std::vector<double> locations;  // 3 per probe
  std::vector<double> times;
  std::vector<std::vector<double>> values;  // per time, one per probe
};
// InputError naming the file and line for a row that is not the time and one number per probe.
ProbeSeries readProbes(const std::string& path);

// A volFieldValue file (postProcessing/meanPressure/0/volFieldValue.dat): '#' lines, then
// "time value" rows. InputError naming the file and line for another row.
struct ValueSeries {
  std::vector<double> times, values;
};
ValueSeries readFieldValue(const std::string& path);

// Both function objects' files of a case run from 0; none when either is missing (a case
// written before they were added, or whose controlDict lost them). A rerun without clearing
// makes volFieldValue_0.dat beside the first file: the newest is read.
struct CentreFiles {
  std::string probesPath, meanPath;
  ProbeSeries probes;
  ValueSeries mean;
};
std::optional<CentreFiles> readCentreFiles(const std::string& casePath);

// The function objects' output directories of a case, so that a run starts without them.
void removeCentreFiles(const std::string& casePath);

}  // namespace wctgv::foam
