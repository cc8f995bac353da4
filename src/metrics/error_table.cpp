#include "metrics/error_table.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/json.hpp"
#include "foam/format.hpp"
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
                        const std::vector<TimeErrors>& times, double noise, const Exact& exact) {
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
  s["acousticNoise"] = json::number(noise);
  s["acousticNoiseMeanFree"] = json::number(acousticNoise(scene, times, true));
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

std::vector<double> measuredTimes(const std::string& csvPath) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(csvPath, ec)) return {};
  const std::string text = readFile(csvPath);
  const std::string header = errorsCsv({});
  if (text.compare(0, header.size(), header) != 0) return {};
  std::vector<double> times;
  for (std::size_t at = header.size(); at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    char* stop = nullptr;
    const std::string line = text.substr(at, end - at);
    const double t = std::strtod(line.c_str(), &stop);
    if (stop != line.c_str() && *stop == ',' && std::isfinite(t)) times.push_back(t);
    at = end + 1;
  }
  return times;
}

std::string resultsName(const std::string& name, Against against) {
  return against == Against::Spectral ? name + "-spectral" : name;
}

std::string writeErrorFiles(const std::string& casePath, const std::string& name,
                            const std::string& solver, const Scene& scene,
                            const std::vector<TimeErrors>& times, const Exact& exact) {
  const std::string dir = casePath + "/postProcessing/" + resultsName(name, exact.kind());
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create: " + ec.message());
  writeFileAtomic(dir + "/errors.csv", errorsCsv(times));
  writeFileAtomic(dir + "/summary.json",
                  summaryJson(casePath, solver, scene, times, acousticNoise(scene, times), exact));
  return dir;
}

}  // namespace wctgv::metrics
