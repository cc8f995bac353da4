// `wctgv errors CASE...`: how far each written time of each case is from the analytic WC-TGV; with
// several cases of one study, the observed convergence order of each norm; with --particles,
// another code's particle files against the scene of the one case (cli/errors_modes.hpp).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "scene/scales.hpp"

namespace CLI {
class App;
}

namespace wctgv::cli {

struct ErrorsOptions {
  std::vector<std::string> cases;
  std::string time = "all";
  // "NORM=MIN": fail (exit 7) when the observed order of NORM is below MIN; needs 2+ cases.
  std::vector<std::string> requireOrder;
  bool allowMixed = false;           // orders of cases whose scenes differ in more than `cells`
  std::string against = "analytic";  // or spectral: the pseudo-spectral reference
  // The Scene, for a case without system/wctgvDict only.
  std::string mach, reynolds, viscous, init, cellValue;
  double length = Scales{}.length, velocity = Scales{}.velocity, density = Scales{}.density,
         pRef = Scales{}.pRef;
  // Another code's particle output (docs/external.md): a directory, a .pvd, a glob or a file,
  // measured against the scene of the one CASE.
  std::string particles, format = "auto", fields, particleArray, label = "external";
  std::vector<double> times;  // one per file, dimensionless, for files without a time
  bool dimensional = false, allowCount = false;
};

void setupErrors(CLI::App& app);
void runErrors(const ErrorsOptions& options, std::ostream& out, std::ostream& err);

}  // namespace wctgv::cli
