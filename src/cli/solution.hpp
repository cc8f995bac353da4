// `wctgv solution`: the analytic WC-TGV at a point or on the cell centres of an N x N grid, in
// the dimensionless variables, as CSV; with --terms DIR, each term of the first-order pressure
// and vorticity on the grid, one CSV per term (docs/solution.md, "The terms").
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
  std::string terms;  // a directory: write the terms there instead of printing the fields
  bool force = false;  // replace the terms directory if it exists and is not empty
};

// Registers the subcommand; on parse it calls runSolution with the options.
void setupSolution(CLI::App& app);
void runSolution(const SolutionOptions& options, std::ostream& out);

// The terms' files, in the order written: P0, P2, P3, P4, W0, W3 (`NAME.csv`, header x,y,NAME,
// the grid's cell centres row by row as the fields' grid; --grid N, 64 when not given).
extern const std::vector<std::string> kTermNames;
// Writes them into options.terms (whole or not at all); IoError when it exists and is not empty
// without force.
void writeTerms(const SolutionOptions& options, std::ostream& out);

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
