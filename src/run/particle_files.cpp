#include "run/particle_files.hpp"

#include <algorithm>
#include <exception>
#include <ostream>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "core/time.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/error_table.hpp"
#include "metrics/particle_errors.hpp"
#include "particles/readers.hpp"
#include "particles/series.hpp"
#include "run/reference.hpp"
#include "sph/output.hpp"

namespace wctgv::run {
namespace {

struct Loaded {
  metrics::ParticleSamples samples;
  double time = 0;  // dimensionless
};

// A file's dimensionless time (--times, else its own), checked to lie in the scene's run.
double timeOf(const Scene& scene, const particles::Frame& frame, const ParticleFileOptions& o,
              std::size_t index) {
  const bool given = !o.times.empty();
  if (!given && !frame.time)
    throw InputError(frame.source +
                     ": no time in the file (none of TimeValue, a .pvd timestep, PySPH's "
                     "solver data); give each file's time with --times");
  const double t = given ? o.times[index]
                   : o.dimensional ? scene.scales.fromTime(*frame.time)
                                   : *frame.time;
  if (!(t >= 0 && (t <= scene.endTime || sameTime(t, scene.endTime))))
    throw InputError(frame.source + ": time " + shortestText(t) +
                     " is outside the scene's run [0, " + shortestText(scene.endTime) +
                     "] (dimensionless" +
                     (o.dimensional && !given ? ", from the file's " + shortestText(*frame.time) + " s"
                                              : "") +
                     ")");
  return t;
}

// One file as the measure takes it, every check against the scene made.
Loaded load(const Scene& scene, const particles::Frame& frame, const ParticleFileOptions& o,
            std::size_t index, std::ostream& log) {
  Loaded l;
  l.time = timeOf(scene, frame, o, index);
  const particles::Resolved fields = particles::resolveFields(frame, o.fields);
  const std::size_t expected = static_cast<std::size_t>(scene.cells) * scene.cells;
  if (fields.x.size() != expected && !o.allowCount)
    throw InputError(frame.source + ": " + std::to_string(fields.x.size()) +
                     " particles, the scene's lattice has " + std::to_string(expected) +
                     " (cells " + std::to_string(scene.cells) +
                     "); --allow-count measures a code that adds or removes particles");
  std::size_t wrapped = 0;
  l.samples = metrics::particleSamples(scene, fields, o.dimensional, wrapped);
  if (wrapped > 0)
    log << "wctgv: warning: " << frame.source << ": " << wrapped
        << " particle(s) outside the domain [0, "
        << formatNumber(o.dimensional ? scene.scales.length : 1.0)
        << ")^2, wrapped onto the torus\n";
  return l;
}

}  // namespace

Measured measureParticleFiles(const std::string& casePath, const std::string& path,
                              const ParticleFileOptions& o, std::ostream& log) {
  Measured r;
  r.path = casePath;
  r.scene = foam::readScene(casePath);
  const auto entries = particles::findSeries(path, o.format);
  if (!o.times.empty() && o.times.size() != entries.size())
    throw UsageError("--times: " + std::to_string(o.times.size()) + " time(s) for " +
                     std::to_string(entries.size()) + " file(s) in " + path);

  // The spectral reference is solved at the measured times, so those are read first; the
  // analytic solution is evaluated anywhere, so each file is read once.
  const std::size_t n = entries.size();
  std::vector<double> times;
  if (o.against == metrics::Against::Spectral) {
    for (std::size_t k = 0; k < n; ++k)
      times.push_back(timeOf(r.scene, particles::readEntry(entries[k], o.particleArray), o, k));
  }
  const auto exact = exactSolution(o.against, r.scene.solutionParameters(), [&] {
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    return sorted;
  }(), casePath, log);

  // The files in parallel, each measured on one thread (the neighbour sums of the vorticity are
  // most of the cost); read one at a time, as Debian's HDF5 is not thread-safe. Failures and
  // warnings are then said in the series' order, the first failure as it was thrown.
  std::vector<metrics::TimeErrors> measured(n);
  std::vector<std::string> warnings(n);
  std::vector<std::exception_ptr> failed(n);
#pragma omp parallel for schedule(dynamic, 1) if (n > 1)
  for (std::size_t k = 0; k < n; ++k) {
    try {
      particles::Frame frame;
#pragma omp critical(wctgv_particle_read)
      {
        try {
          frame = particles::readEntry(entries[k], o.particleArray);
        } catch (...) {
          failed[k] = std::current_exception();
        }
      }
      if (failed[k]) continue;
      std::ostringstream said;
      const Loaded l = load(r.scene, frame, o, k, said);
      warnings[k] = said.str();
      // Named by its time as sph::timeName names a time directory (12 digits): a series' file names
      // need not differ (a .pvd of dir/particles.vtp), and a code's times carry its round-off.
      measured[k] =
          metrics::particleErrors(r.scene, *exact, l.samples, l.time, sph::timeName(l.time));
    } catch (...) {
      failed[k] = std::current_exception();
    }
  }
  std::vector<std::pair<double, std::string>> seen;  // time, file: two files of one time
  for (std::size_t k = 0; k < n; ++k) {
    if (failed[k]) std::rethrow_exception(failed[k]);
    log << warnings[k];
    for (const auto& [t, file] : seen)
      if (sameTime(t, measured[k].time))
        throw InputError(entries[k].file + ": time " + shortestText(measured[k].time) +
                         " again (also " + file + "); one file a time");
    seen.emplace_back(measured[k].time, entries[k].file);
    r.times.push_back(std::move(measured[k]));
  }
  std::sort(r.times.begin(), r.times.end(),
            [](const metrics::TimeErrors& a, const metrics::TimeErrors& b) { return a.time < b.time; });
  const std::string dir =
      metrics::writeErrorFiles(casePath, o.resultsName, o.solver, r.scene, r.times, *exact);
  log << casePath << ": " << o.solver << ", " << r.times.size() << " times from " << path
      << ", acoustic noise " << fourDigits(metrics::acousticNoise(r.scene, r.times))
      << " (mean-free " << fourDigits(metrics::acousticNoise(r.scene, r.times, true)) << ") -> "
      << dir << "/errors.csv\n";
  return r;
}

}  // namespace wctgv::run
