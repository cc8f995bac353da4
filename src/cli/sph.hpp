// `wctgv sph CASE`: the delta-SPH solver on the Scene `wctgv init` wrote (same domain, Mach,
// Reynolds, initial state, end and write times), judged by the same metrics as the mesh solver.
#pragma once

#include <iosfwd>
#include <map>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace wctgv::cli {

struct SphOptions {
  std::string casePath;
  int threads = 0;          // 0: OpenMP's default
  bool progress = false;    // force the progress line even when stderr is not a terminal
  // The settings users change most, written into the case's wctgvDict before the run so that
  // the case stays the record of what ran; empty: as the case has it.
  std::string shifting, diffusion;
  std::optional<double> disorder;  // sph.disorder, sph.seed: a disordered start
  std::optional<int> seed;
  // The runner's own settings (engine, with-errors: run::Setting), by name.
  std::map<std::string, std::string> settings;
  std::string against = "analytic";  // or spectral
};

void setupSph(CLI::App& app);
void runSph(const SphOptions& options, std::ostream& out, std::ostream& err);

}  // namespace wctgv::cli
