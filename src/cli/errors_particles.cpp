// `wctgv errors CASE --particles PATH`: another code's particle files (docs/external.md) against
// the scene of the one CASE, with the particle measure of `wctgv sph`.
#include <filesystem>
#include <ostream>

#include "cli/errors_modes.hpp"
#include "particles/fields.hpp"
#include "particles/format.hpp"
#include "run/particle_files.hpp"

namespace wctgv::cli::errors {

void runParticleFiles(const ErrorsOptions& o, std::ostream& out) {
  const std::string& path = o.cases[0];
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) throw IoError(path + ": no such case directory");
  run::ParticleFileOptions po;
  po.format = particles::parseFormat(o.format, "--format");
  po.fields = particles::parseFieldMap(o.fields, "--fields");
  po.particleArray = o.particleArray;
  po.times = o.times;
  po.dimensional = o.dimensional;
  po.allowCount = o.allowCount;
  po.against = metrics::parseAgainst(o.against, "--against");
  po.solver = o.label;
  out << metrics::timesTable(run::measureParticleFiles(path, o.particles, po, out).times);
}

}  // namespace wctgv::cli::errors
