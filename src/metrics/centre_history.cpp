#include "metrics/centre_history.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "core/time.hpp"
#include "foam/format.hpp"

namespace wctgv::metrics {
namespace {

const char* const kHeader = "time,pCentre,pMean,pCentreExact";

std::string num(double v) {
  return std::isfinite(v) ? foam::number(v) : std::string("nan");
}

}  // namespace

std::string centreCsv(const CentreHistory& history) {
  std::string s = std::string(kHeader) + "\n";
  for (const CentreRow& r : history)
    s += num(r.time) + "," + num(r.pCentre) + "," + num(r.pMean) + "," + num(r.pCentreExact) + "\n";
  return s;
}

CentreHistory readCentreCsv(const std::string& path) {
  const std::string text = readFile(path);
  CentreHistory h;
  long line = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string row = text.substr(pos, end - pos);
    pos = end + 1;
    if (++line == 1) {
      if (row != kHeader)
        throw InputError(path, line,
                         "expected the header '" + std::string(kHeader) + "', got '" + row + "'");
      continue;
    }
    if (row.empty()) continue;
    double v[4];
    const char* s = row.c_str();
    for (int i = 0; i < 4; ++i) {
      char* stop = nullptr;
      v[i] = std::strtod(s, &stop);
      const char want = i < 3 ? ',' : '\0';
      if (stop == s || *stop != want)
        throw InputError(path, line, "expected 4 numbers separated by commas, got '" + row + "'");
      s = stop + (i < 3 ? 1 : 0);
    }
    h.push_back({v[0], v[1], v[2], v[3]});
  }
  if (line == 0)
    throw InputError(path, 1,
                     "expected the header '" + std::string(kHeader) + "', got an empty file");
  return h;
}

std::optional<CentreHistory> readCentreHistory(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_regular_file(dir + "/centre.csv", ec)) return std::nullopt;
  return readCentreCsv(dir + "/centre.csv");
}

double centreError(const Scene& scene, const Exact& exact, const CentreRow& r, bool meanFree) {
  const double F = analytic::Solution(scene.solutionParameters()).decay(r.time);
  const double e = meanFree ? r.pCentre - r.pMean - (r.pCentreExact - exact.meanPressure(r.time))
                            : r.pCentre - r.pCentreExact;
  return e / (0.5 * F * F);
}

double historyNoise(const Scene& scene, const Exact& exact, const CentreHistory& h, bool meanFree) {
  if (h.size() < 2) return NAN;
  double integral = 0, previous = centreError(scene, exact, h[0], meanFree);
  for (std::size_t i = 1; i < h.size(); ++i) {
    const double e = centreError(scene, exact, h[i], meanFree);
    integral += 0.5 * (previous * previous + e * e) * (h[i].time - h[i - 1].time);
    previous = e;
  }
  return std::sqrt(integral / (h.back().time - h.front().time));
}

CentreRow particleRow(const Scene& scene, const Exact& exact, const ParticleSamples& P,
                      double time) {
  // As compare() weighs it, in the same order: at a written time the same mean to the bit.
  double total = 0, mean = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    total += P.volume[i];
    mean += P.p[i] * P.volume[i];
  }
  return {time, particleCentrePressure(scene, exact, P, time), mean / total,
          exact.centrePressure(time)};
}

CentreHistory referenceHistory(const analytic::Parameters& parameters,
                               const reference::Options& options, const std::vector<double>& times,
                               const Exact& exact) {
  reference::Solver solver(parameters, options);
  CentreHistory h;
  auto sample = [&] {
    const reference::Snapshot s = solver.snapshot();
    h.push_back(
        {s.time, s.centrePressure(), SpectralExact::meanPressure(s), exact.centrePressure(s.time)});
  };
  sample();
  for (double t : times) {
    const double span = t - solver.time();
    if (span <= 0.0) continue;
    // reference::Solver::advance's own division of the span, one step a call.
    const long count =
        std::max(1L, static_cast<long>(std::ceil(span / solver.maxTimeStep() - 1e-9)));
    const double start = solver.time(), dt = span / static_cast<double>(count);
    for (long k = 1; k < count; ++k) {
      solver.advance(start + dt * static_cast<double>(k));
      sample();
    }
    solver.advance(t);
    sample();
  }
  return h;
}

CentreRow meshRow(const Scene& scene, const Exact& exact, const CentreStencil& st,
                  const FvMesh& mesh, const std::vector<double>& p, double time) {
  std::vector<double> at;
  for (std::size_t c : st.cells) at.push_back(p[c]);
  double total = 0, mean = 0;
  for (std::size_t c = 0; c < mesh.cells(); ++c) {
    total += mesh.volume(c);
    mean += p[c] * mesh.volume(c);
  }
  return {time, centreValue(scene, st, at), mean / total, centreExact(scene, st, exact, time)};
}

CentreHistory probeHistory(const Scene& scene, const Exact& exact, const CentreStencil& st,
                           const foam::CentreFiles& f, const CentreRow& initial) {
  const Scales& s = scene.scales;
  const auto& loc = f.probes.locations;
  const double tol = 1e-9 * s.length;
  bool same = loc.size() == 3 * st.cells.size();
  for (std::size_t i = 0; same && i < st.cells.size(); ++i)
    same = std::abs(loc[3 * i] - st.x[i] * s.length) <= tol &&
           std::abs(loc[3 * i + 1] - st.y[i] * s.length) <= tol;
  if (!same)
    throw InputError(f.probesPath + ": the probes are not at the " +
                     std::to_string(st.cells.size()) +
                     " cell centres nearest the domain centre that wctgv init writes (" +
                     std::to_string(loc.size() / 3) + " probes)");
  const std::size_t n = std::min(f.probes.times.size(), f.mean.times.size());
  CentreHistory h{initial};
  for (std::size_t k = 0; k < n; ++k) {
    if (!sameTime(f.probes.times[k], f.mean.times[k]))
      throw InputError(f.meanPath + ": step " + std::to_string(k + 1) + " is at time " +
                       shortestText(f.mean.times[k]) + ", but " + f.probesPath + " has " +
                       shortestText(f.probes.times[k]));
    std::vector<double> p(f.probes.values[k].size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = s.fromPressure(f.probes.values[k][i]);
    const double t = s.fromTime(f.probes.times[k]);
    h.push_back({t, centreValue(scene, st, p), s.fromPressure(f.mean.values[k]),
                 centreExact(scene, st, exact, t)});
  }
  return h;
}

}  // namespace wctgv::metrics
