// `wctgv init CASE`: the WC-TGV as a ready-to-run OpenFOAM case.
#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace wctgv::cli {

struct InitOptions {
  std::string casePath;
  int cells = 64;
  double mach = 0.1;
  std::string reynolds = "100";
  std::string init = "wc";
  std::string solver = "sonicLiquidFoam";
  std::string cellValue = "average";
  double length = 1.0, velocity = 1.0, density = 1.0, pRef = 0.0;
  double endTime = 1.0, writeInterval = 0.1, courant = 0.2;
  std::string format = "ascii";
  bool force = false;
};

void setupInit(CLI::App& app);
// Prints what it wrote to `out`, warnings to `err`.
void runInit(const InitOptions& options, std::ostream& out, std::ostream& err);

}  // namespace wctgv::cli
