// Another code's particle output measured against the scene of a case: every file of a series
// (particles/series.hpp) read, its fields found (particles/fields.hpp), checked against the
// scene, and measured by the one particle measurement (metrics/particle_errors.hpp) that the
// built-in SPH uses. `wctgv errors --particles` and the `external` runner are this function.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "metrics/exact.hpp"
#include "particles/fields.hpp"
#include "particles/format.hpp"
#include "run/runner.hpp"

namespace wctgv::run {

struct ParticleFileOptions {
  particles::Format format = particles::Format::Auto;
  particles::FieldMap fields;
  std::string particleArray;  // a PySPH file's particle array; default the only one, or "fluid"
  // One dimensionless time per file, in the series' order, for files that carry none.
  std::vector<double> times;
  bool dimensional = false;  // positions, fields, times and masses in the scene's units
  bool allowCount = false;   // a particle count other than the scene's N^2 is measured anyway
  metrics::Against against = metrics::Against::Analytic;
  // CASE/postProcessing/<resultsName>, and summary.json's "solver".
  std::string resultsName = "wctgv-particles";
  std::string solver = "external";
};

// Measures every file of `path` and writes errors.csv and summary.json, then prints a line and
// the table on `log`. All or nothing: a file that cannot be measured is an InputError (exit 3)
// naming it, the field and the value, and nothing is written. Positions outside the domain are
// wrapped onto the torus, with a warning.
Measured measureParticleFiles(const std::string& casePath, const std::string& path,
                              const ParticleFileOptions& options, std::ostream& log);

}  // namespace wctgv::run
