// `wctgv export CASE`: the scene's initial state for another code, as particles on the built-in
// SPH's lattice (optionally perturbed) or as the mesh's cells (particles/initial_state.hpp),
// written as CSV, VTK or H5Part (particles/writers.hpp).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace wctgv::cli {

struct ExportOptions {
  std::string casePath;
  std::string format;  // csv, vtp, h5part, vti (cells only); empty: from --output's extension
  std::string output;  // empty: CASE/export/initial.<ext> (cells: initial-cells.<ext>)
  bool dimensional = false;
  double perturb = 0.0;
  std::uint64_t seed = 1;
  bool seedGiven = false;
  std::string mesh;  // "", centre or average
  bool force = false;
};

void setupExport(CLI::App& app);
// Prints the one-line summary to `out`; returns nothing, throws the error tree.
void runExport(const ExportOptions& options, std::ostream& out);

}  // namespace wctgv::cli
