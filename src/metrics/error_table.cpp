#include "metrics/error_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/json.hpp"
#include "foam/format.hpp"
#include "metrics/centre_spectrum.hpp"
#include "metrics/norm_table.hpp"

namespace wctgv::metrics {
namespace {

std::string num(double v) {
  return std::isfinite(v) ? foam::number(v) : std::string("nan");
}

}  // namespace

std::vector<std::string> errorColumns() {
  std::vector<std::string> c;
  for (const Column& col : columns()) c.push_back(col.name);
  return c;
}

std::vector<double> errorRow(const TimeErrors& t) {
  std::vector<double> v;
  for (const Column& col : columns()) v.push_back(col.value(t));
  return v;
}

std::string errorsCsv(const std::vector<TimeErrors>& times) {
  std::string s;
  const auto cols = errorColumns();
  for (std::size_t i = 0; i < cols.size(); ++i) s += (i ? "," : "") + cols[i];
  s += '\n';
  for (const auto& t : times) {
    const auto row = errorRow(t);
    for (std::size_t i = 0; i < row.size(); ++i) s += (i ? "," : "") + num(row[i]);
    s += '\n';
  }
  return s;
}

std::string summaryJson(const std::string& casePath, const std::string& solver, const Scene& scene,
                        const std::vector<TimeErrors>& times, const Exact& exact,
                        const CentreHistory* history) {
  const auto& sc = scene.scales;
  json::Json s;
  s["case"] = casePath;
  s["solver"] = solver;
  s["scene"] = {{"mach", json::number(sc.mach)},
                {"reynolds", json::number(sc.reynolds)},  // inviscid: null
                {"cells", scene.cells},
                {"viscousForm", analytic::toString(scene.viscousForm)},
                {"initialState", analytic::toString(scene.initialState)},
                {"cellValue", toString(scene.cellValue)}};
  s["against"] = toString(exact.kind());
  if (exact.kind() == Against::Spectral) s["referenceSelfCheck"] = json::number(exact.selfCheck());
  s["times"] = times.size();
  const double sampled = acousticNoise(scene, times),
               sampledFree = acousticNoise(scene, times, true);
  if (history) {
    s["acousticNoise"] = json::number(historyNoise(scene, exact, *history));
    s["acousticNoiseMeanFree"] = json::number(historyNoise(scene, exact, *history, true));
  } else {
    s["acousticNoise"] = json::number(sampled);
    s["acousticNoiseMeanFree"] = json::number(sampledFree);
  }
  s["acousticNoiseSampled"] = json::number(sampled);
  s["acousticNoiseSampledMeanFree"] = json::number(sampledFree);
  s["acousticNoiseFrom"] = history ? "history" : "writes";
  if (history) {
    std::vector<double> t, e;
    for (const CentreRow& r : *history) {
      t.push_back(r.time);
      e.push_back(centreError(scene, exact, r, false));
    }
    json::Json peaks = json::Json::array(), modes = json::Json::array();
    for (const SpectralPeak& p : spectrumPeaks(t, e))
      peaks.push_back(
          {{"frequency", json::number(p.frequency)}, {"amplitude", json::number(p.amplitude)}});
    for (const AcousticMode& m : acousticModes(scene.scales.mach))
      modes.push_back({{"k", json::number(m.k)},
                       {"frequency", json::number(m.frequency)},
                       {"atCentre", m.atCentre}});
    s["centreSpectrum"] = {{"peaks", peaks}, {"acousticModes", modes}};
  }
  const auto cols = errorColumns();
  auto object = [&](const std::vector<double>& row) {
    json::Json o = json::Json::object();
    for (std::size_t i = 0; i < cols.size(); ++i) o[cols[i]] = json::number(row[i]);
    return o;
  };
  if (!times.empty()) {
    s["latest"] = object(errorRow(times.back()));
    std::vector<double> worst(cols.size(), 0.0);
    for (const auto& t : times) {
      const auto row = errorRow(t);
      for (std::size_t i = 0; i < row.size(); ++i)
        if (std::isfinite(row[i])) worst[i] = std::max(worst[i], std::abs(row[i]));
    }
    s["maxAbsOverTime"] = object(worst);
  }
  if (exact.kind() == Against::Spectral)
    s["note"] = "against the spectral solution of the full equations: no model error";
  else
    s["note"] = sc.isInviscid()
                    ? "inviscid: the analytic solution is exact to O(Ma^4)"
                    : "viscous: the analytic solution carries an O(Ma^2/Re) model error";
  return json::dump(s);
}

double ErrorTable::at(std::size_t row, const std::string& column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  return it == columns.end() ? std::nan("")
                             : rows[row][static_cast<std::size_t>(it - columns.begin())];
}

ErrorTable readErrorTable(const std::string& path) {
  ErrorTable t;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return t;
  const std::string text = readFile(path);
  std::size_t pos = 0;
  long line = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string row = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (row.empty()) continue;
    std::vector<std::string> cells;
    for (std::size_t a = 0;;) {
      const std::size_t b = row.find(',', a);
      cells.push_back(row.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(path, line,
                       "expected " + std::to_string(t.columns.size()) + " values, got " +
                           std::to_string(cells.size()));
    std::vector<double> values;
    for (const auto& c : cells) {
      char* stop = nullptr;
      values.push_back(std::strtod(c.c_str(), &stop));
      if (c.empty() || *stop != '\0')
        throw InputError(path, line, "expected a number, got '" + c + "'");
    }
    t.rows.push_back(std::move(values));
  }
  return t;
}

std::vector<double> measuredTimes(const std::string& csvPath) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(csvPath, ec)) return {};
  const ErrorTable table = readErrorTable(csvPath);
  if (table.columns != errorColumns()) return {};
  std::vector<double> times;
  for (const auto& row : table.rows)
    if (std::isfinite(row[0])) times.push_back(row[0]);
  return times;
}

std::string resultsName(const std::string& name, Against against) {
  return against == Against::Spectral ? name + "-spectral" : name;
}

std::string writeErrorFiles(const std::string& casePath, const std::string& name,
                            const std::string& solver, const Scene& scene,
                            const std::vector<TimeErrors>& times, const Exact& exact,
                            const CentreHistory* history) {
  const std::string dir = casePath + "/postProcessing/" + resultsName(name, exact.kind());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create: " + ec.message());
  writeFileAtomic(dir + "/errors.csv", errorsCsv(times));
  // A stale history would contradict the summary's acousticNoiseFrom.
  if (history)
    writeFileAtomic(dir + "/centre.csv", centreCsv(*history));
  else
    std::filesystem::remove(dir + "/centre.csv", ec);
  writeFileAtomic(dir + "/summary.json",
                  summaryJson(casePath, solver, scene, times, exact, history));
  return dir;
}

}  // namespace wctgv::metrics
