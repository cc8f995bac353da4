// `wctgv reference`: the pseudo-spectral solution of the full compressible equations at a point or
// on the cell centres of an N x N grid, with the flags and the CSV of `wctgv solution`.
#pragma once

#include <iosfwd>

#include "cli/solution.hpp"
#include "reference/spectral.hpp"

namespace CLI {
class App;
}

namespace wctgv::cli {

struct ReferenceOptions : SolutionOptions {
  int modes = reference::Options{}.modes;
  bool check = true;  // repeat with 1.5x the modes and half the step; report the difference
};

void setupReference(CLI::App& app);
// CSV on `out`; what was solved and the self-check on `err`.
void runReference(const ReferenceOptions& options, std::ostream& out, std::ostream& err);

}  // namespace wctgv::cli
