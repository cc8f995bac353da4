#include "foam/centre_probes.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/format.hpp"

namespace wctgv::foam {
namespace {

// The numbers of a row, split at blanks; false at the first word that is not one.
bool numbers(const std::string& row, std::vector<double>& out) {
  out.clear();
  const char* s = row.c_str();
  while (*s) {
    while (*s == ' ' || *s == '\t' || *s == '\r') ++s;
    if (!*s) break;
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || (*end && *end != ' ' && *end != '\t' && *end != '\r')) return false;
    out.push_back(v);
    s = end;
  }
  return true;
}

// Each line of `path` with its number; the lines of a file being appended to are whole up to the
// last newline.
template <class F>
void eachLine(const std::string& path, F&& f) {
  const std::string text = readFile(path);
  long line = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // a row still being written
    ++line;
    f(text.substr(pos, end - pos), line);
    pos = end + 1;
  }
}

std::string newest(const fs::path& dir, const std::string& stem, const std::string& ext) {
  std::error_code ec;
  std::string best;
  fs::file_time_type bestTime{};
  if (!fs::is_directory(dir, ec)) return best;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(stem, 0) != 0 || name.size() < ext.size() ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0 || !e.is_regular_file(ec))
      continue;
    const auto t = e.last_write_time(ec);
    if (best.empty() || t > bestTime) {
      best = e.path().string();
      bestTime = t;
    }
  }
  return best;
}

}  // namespace

std::vector<std::size_t> centreCells(const MeshGeometry& g, double length) {
  const std::size_t n = g.cellVolumes.size();
  std::vector<std::pair<double, std::size_t>> d(n);
  for (std::size_t c = 0; c < n; ++c) {
    const double dx = g.cellCentres[3 * c] - 0.5 * length;
    const double dy = g.cellCentres[3 * c + 1] - 0.5 * length;
    d[c] = {dx * dx + dy * dy, c};
  }
  const std::size_t k = std::min(kCentreCells, n);
  std::partial_sort(d.begin(), d.begin() + static_cast<long>(k), d.end());
  std::vector<std::size_t> out(k);
  for (std::size_t i = 0; i < k; ++i) out[i] = d[i].second;
  return out;
}

std::string centreFunctions(const MeshGeometry& g, double length) {
  std::string s =
      "\n// wctgv: the centre pressure and the mean pressure at every time step, which `wctgv "
      "errors`\n// turns into postProcessing/wctgv/centre.csv (docs/usage.md).\nfunctions\n{\n"
      "    " +
      std::string(kCentreProbes) +
      "\n    {\n"
      "        type            probes;\n"
      "        libs            (\"libsampling.so\");\n"
      "        writeControl    timeStep;\n"
      "        writeInterval   1;\n"
      "        writePrecision  17;\n"
      "        // The cells' own values: wctgv fits its centre value to them.\n"
      "        interpolationScheme cell;\n"
      "        fields          (p);\n"
      "        probeLocations\n        (\n";
  for (std::size_t c : centreCells(g, length))
    s += "            (" + number(g.cellCentres[3 * c]) + " " + number(g.cellCentres[3 * c + 1]) +
         " " + number(g.cellCentres[3 * c + 2]) + ")\n";
  s += "        );\n    }\n    " + std::string(kMeanPressure) +
       "\n    {\n"
       "        type            volFieldValue;\n"
       "        libs            (\"libfieldFunctionObjects.so\");\n"
       "        writeControl    timeStep;\n"
       "        writeInterval   1;\n"
       "        writePrecision  17;\n"
       "        log             false;\n"
       "        writeFields     false;\n"
       "        regionType      all;\n"
       "        operation       volAverage;\n"
       "        fields          (p);\n"
       "    }\n}\n";
  return s;
}

ProbeSeries readProbes(const std::string& path) {
  ProbeSeries r;
  std::vector<double> row;
  eachLine(path, [&](const std::string& text, long line) {
    if (text.rfind("# Probe ", 0) == 0 && text.size() > 8 && text[8] >= '0' && text[8] <= '9') {
      const std::size_t open = text.find('('), close = text.find(')');
      if (open == std::string::npos || close == std::string::npos || close < open ||
          !numbers(text.substr(open + 1, close - open - 1), row) || row.size() != 3)
        throw InputError(path, line, "expected '# Probe i (x y z)', got '" + text + "'");
      r.locations.insert(r.locations.end(), row.begin(), row.end());
      return;
    }
    if (text.empty() || text[0] == '#') return;
    const std::size_t probes = r.locations.size() / 3;
    if (!numbers(text, row) || row.size() != probes + 1)
      throw InputError(
          path, line,
          "expected the time and " + std::to_string(probes) + " values, got '" + text + "'");
    r.times.push_back(row[0]);
    r.values.emplace_back(row.begin() + 1, row.end());
  });
  return r;
}

ValueSeries readFieldValue(const std::string& path) {
  ValueSeries r;
  std::vector<double> row;
  eachLine(path, [&](const std::string& text, long line) {
    if (text.empty() || text[0] == '#') return;
    if (!numbers(text, row) || row.size() != 2)
      throw InputError(path, line, "expected the time and one value, got '" + text + "'");
    r.times.push_back(row[0]);
    r.values.push_back(row[1]);
  });
  return r;
}

std::optional<CentreFiles> readCentreFiles(const std::string& casePath) {
  const fs::path post = fs::path(casePath) / "postProcessing";
  const std::string probes = newest(post / kCentreProbes / "0", "p", "p");
  const std::string mean = newest(post / kMeanPressure / "0", "volFieldValue", ".dat");
  if (probes.empty() || mean.empty()) return std::nullopt;
  return CentreFiles{probes, mean, readProbes(probes), readFieldValue(mean)};
}

void removeCentreFiles(const std::string& casePath) {
  for (const char* name : {kCentreProbes, kMeanPressure}) {
    const fs::path dir = fs::path(casePath) / "postProcessing" / name;
    std::error_code ec;
    fs::remove_all(dir, ec);
    if (ec) throw IoError(dir.string() + ": cannot remove: " + ec.message());
  }
}

}  // namespace wctgv::foam
