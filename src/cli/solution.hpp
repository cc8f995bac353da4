// `wctgv solution`: the analytic WC-TGV at a point or on the cell centres of an N x N grid, in
// the dimensionless variables, as CSV.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "analytic/wctgv_solution.hpp"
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

// Shared with `wctgv reference`, which takes the same flags and prints the same CSV.
void addSolutionFlags(CLI::App& sub, SolutionOptions& options);
// UsageError for a flag out of range.
analytic::Parameters solutionParameters(const SolutionOptions& options);
// The CSV of the point (x, y) or the grid's cell centres, with `evaluate` filling the fields on the
// tensor grid (xs, ys) as analytic::Solution::evaluateGrid does.
using GridEvaluator =
    std::function<void(const std::vector<double>& xs, const std::vector<double>& ys,
                       const analytic::FieldArrays& out)>;
void printSolution(const SolutionOptions& options, const GridEvaluator& evaluate,
                   std::ostream& out);

}  // namespace wctgv::cli
