// `wctgv solution`: the analytic WC-TGV at a point or on the cell centres of an N x N grid, in
// the dimensionless variables, as CSV.
#pragma once

#include <iosfwd>
#include <string>

#include "scene/scene.hpp"

namespace CLI {
class App;
}

namespace wctgv::cli {

struct SolutionOptions {
  double x = 0.5, y = 0.5, t = 0.0;
  double mach = Scales{}.mach;
  std::string reynolds = defaultText("reynolds");
  std::string viscous = defaultText("viscousForm");
  bool classic = false;
  int grid = 0;  // 0: the single point (x, y)
};

// Registers the subcommand; on parse it calls runSolution with the options.
void setupSolution(CLI::App& app);
void runSolution(const SolutionOptions& options, std::ostream& out);

}  // namespace wctgv::cli
