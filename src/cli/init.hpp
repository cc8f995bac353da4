// `wctgv init CASE`: the WC-TGV as a ready-to-run OpenFOAM case.
#pragma once

#include <iosfwd>
#include <string>

#include "scene/scene.hpp"

namespace CLI {
class App;
}

namespace wctgv::cli {

// The defaults are the Scene's own (scene/scene.hpp), so `wctgv init` writes Scene{}.
struct InitOptions {
  std::string casePath;
  int cells = Scene{}.cells;
  double mach = Scene{}.scales.mach;
  std::string reynolds = defaultText("reynolds");
  std::string init = defaultText("initialState");
  std::string solver = defaultText("solver");
  std::string cellValue = defaultText("cellValue");
  double length = Scene{}.scales.length, velocity = Scene{}.scales.velocity,
         density = Scene{}.scales.density, pRef = Scene{}.scales.pRef;
  double endTime = Scene{}.endTime, writeInterval = Scene{}.writeInterval,
         courant = Scene{}.courant;
  std::string format = defaultText("format");
  bool force = false;
  bool allowLong = false;  // more than 1e6 time steps
};

void setupInit(CLI::App& app);
// Prints what it wrote to `out`, warnings to `err`.
void runInit(const InitOptions& options, std::ostream& out, std::ostream& err);

}  // namespace wctgv::cli
