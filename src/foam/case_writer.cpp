#include "foam/case_writer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "foam/centre_probes.hpp"
#include "foam/field_writer.hpp"
#include "foam/format.hpp"
#include "foam/mesh.hpp"
#include "foam/mesh_geometry.hpp"
#include "foam/scene_dict.hpp"

namespace wctgv::foam {

namespace {
// Reference temperature and heat capacity of rhoPimpleFoam's thermo: the energy equation is
// solved but, with gamma = 1 and an isothermal start, T stays at T0; the values only set scales.
constexpr double kReferenceTemperature = 300.0;
constexpr double kHeatCapacity = 1000.0;
}  // namespace

std::string templateRoot() {
  if (const char* dir = std::getenv("WCTGV_FOAMCASE_DIR"); dir && *dir) return dir;
  return WCTGV_FOAMCASE_DIR;
}

std::map<std::string, std::string> templateValues(const Scene& scene) {
  const auto& s = scene.scales;
  const double psi = s.compressibility();
  return {
      {"END_TIME", number(s.toTime(scene.endTime))},
      {"DELTA_T", number(s.toTime(timeStep(scene)))},
      {"WRITE_INTERVAL", number(s.toTime(scene.writeInterval))},
      {"WRITE_FORMAT", toString(scene.format)},
      {"WRITE_PRECISION", "17"},
      {"TIME_PRECISION", std::to_string(timePrecision(scene))},
      {"RHO0", number(s.density)},
      {"P0", number(s.pRef)},
      {"PSI", number(psi)},
      {"MU", number(s.dynamicViscosity())},
      // adiabaticPerfectFluid: rho = rho0 ((p + B)/(p0 + B))^(1/gamma); with gamma = 1 and
      // B = rho0/psi - p0 it is exactly the linear rho = rho0 + psi (p - p0).
      {"B", number(s.density / psi - s.pRef)},
      {"T0", number(kReferenceTemperature)},
      {"CV", number(kHeatCapacity)},
  };
}

std::string instantiateText(const std::string& text, const std::string& file,
                            const std::map<std::string, std::string>& values) {
  std::string result;
  result.reserve(text.size());
  long line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '@') {
      result += text[i];
      continue;
    }
    const std::size_t end = text.find('@', i + 1);
    const std::string name = end == std::string::npos ? "" : text.substr(i + 1, end - i - 1);
    const auto it = values.find(name);
    if (it == values.end())
      throw InputError(file, line,
                       "placeholder '@" + name + "@' has no value; known: END_TIME, DELTA_T, ...");
    result += it->second;
    i = end;
  }
  return result;
}

void instantiateTemplate(const std::string& templateDir, const std::string& caseDir,
                         const std::map<std::string, std::string>& values) {
  std::error_code ec;
  if (!fs::is_directory(templateDir, ec))
    throw IoError(templateDir + ": template case not found (set WCTGV_FOAMCASE_DIR)");
  for (const auto& entry : fs::recursive_directory_iterator(templateDir)) {
    const fs::path rel = fs::relative(entry.path(), templateDir);
    const fs::path out = fs::path(caseDir) / rel;
    if (entry.is_directory()) {
      fs::create_directories(out);
      continue;
    }
    const std::string result =
        instantiateText(readFile(entry.path()), entry.path().string(), values);
    fs::create_directories(out.parent_path());
    writeFileAtomic(out, result);
  }
}

namespace {

std::vector<PatchCondition> periodicBoundary() {
  std::vector<PatchCondition> b;
  for (const auto& name : periodicSquarePatches())
    b.push_back({name, name == "frontAndBack" ? "empty" : "cyclic"});
  return b;
}

}  // namespace

std::vector<VolField> initialFields(const Scene& scene) {
  const analytic::Solution solution(scene.solutionParameters());
  const auto& s = scene.scales;
  const auto n = static_cast<std::size_t>(scene.cells);
  const double h = scene.cellSize();
  std::vector<double> centres(n);
  for (std::size_t i = 0; i < n; ++i) centres[i] = (static_cast<double>(i) + 0.5) * h;
  const double width = scene.cellValue == CellValue::Average ? h : 0.0;

  const std::size_t count = n * n;
  std::vector<double> u(count), v(count), p(count);
  solution.evaluateGrid(0.0, centres.data(), n, centres.data(), n, width, width,
                        {u.data(), v.data(), p.data(), nullptr, nullptr});

  std::vector<VolField> fields;
  VolField U{"U", "[0 1 -1 0 0 0 0]", 3, std::vector<double>(3 * count), {}, periodicBoundary()};
  for (std::size_t c = 0; c < count; ++c) {
    U.values[3 * c] = s.toVelocity(u[c]);
    U.values[3 * c + 1] = s.toVelocity(v[c]);
    U.values[3 * c + 2] = 0.0;
  }
  fields.push_back(std::move(U));
  VolField P{"p", "[1 -1 -2 0 0 0 0]", 1, std::move(p), {}, periodicBoundary()};
  for (double& x : P.values) x = s.toPressure(x);
  fields.push_back(std::move(P));
  if (scene.solver == FoamSolver::RhoPimpleFoam)
    fields.push_back({"T", "[0 0 0 1 0 0 0]", 1, {}, {kReferenceTemperature}, periodicBoundary()});
  return fields;
}

std::string foamFileName(const std::string& casePath) {
  fs::path p = fs::absolute(casePath).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "CASE/"
  return p.filename().string() + ".foam";
}

double timeStep(const Scene& scene) {
  const double dx = scene.cellSize();
  const auto& s = scene.scales;
  double dt = scene.courant * dx / (1.0 / s.mach + 1.0);
  if (!s.isInviscid()) dt = std::min(dt, 0.25 * dx * dx / s.nu());
  const double steps = std::ceil(scene.writeInterval / dt - 1e-9);
  return scene.writeInterval / steps;
}

namespace {

// A time's name as OpenFOAM's Time::timeName makes it with `timeFormat general`.
std::string timeName(double t, int precision) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", precision, t);
  return text;
}

}  // namespace

std::vector<std::string> writtenTimeNames(const Scene& scene, int precision) {
  const auto& s = scene.scales;
  // As controlDict gives them: number() writes the shortest text that reads back to the double.
  const double dt = s.toTime(timeStep(scene)), interval = s.toTime(scene.writeInterval);
  const double end = s.toTime(scene.endTime);
  constexpr double kSmall = 1e-15;   // OpenFOAM's SMALL
  constexpr int kMaxPrecision = 18;  // Time::maxPrecision_, 3 + digits10
  std::vector<std::string> names{"0"};
  double t = 0;
  long written = 0;
  int p = precision;
  while (t < end - 0.5 * dt) {
    t += dt;
    const auto index = static_cast<long>((t + 0.5 * dt) / interval);
    if (index <= written) continue;
    written = index;
    const double tolerance = std::max(std::min(std::pow(10.0, -p), 0.1 * dt), kSmall);
    std::string name = timeName(t, p);
    while (p < kMaxPrecision && std::abs(std::strtod(name.c_str(), nullptr) - t) > tolerance)
      name = timeName(t, ++p);
    names.push_back(name);
  }
  return names;
}

int timePrecision(const Scene& scene) {
  const auto& s = scene.scales;
  const double dt = s.toTime(timeStep(scene));
  const double end = s.toTime(scene.endTime);
  // 10 digits at least: the function objects' files give each step's time as its name, and
  // sameTime (1e-9) must match them with the probes' full-precision times.
  int fewest = 10;
  while (fewest < 15 && timeName(end, fewest) == timeName(end - dt, fewest)) ++fewest;
  // More digits only show the sum's round-off sooner (OpenFOAM adds them where a name strays
  // 10^-digits from the sum): the fewest that give every written time a name of its own.
  for (int p = fewest; p < 17; ++p) {
    const auto names = writtenTimeNames(scene, p);
    if (std::set<std::string>(names.begin(), names.end()).size() == names.size()) return p;
  }
  return 17;
}

long plannedSteps(const Scene& scene) {
  return std::lround(scene.endTime / timeStep(scene));
}

void requireFewSteps(const Scene& scene, bool allowLong) {
  const long steps = plannedSteps(scene);
  if (steps > kMaxSteps && !allowLong)
    throw UsageError("the case would take " + std::to_string(steps) + " time steps (dt " +
                     formatNumber(timeStep(scene)) + " to t = " + formatNumber(scene.endTime) +
                     "), more than 1e6; check --reynolds, --courant and --end-time, or pass "
                     "--allow-long");
}

void writeCase(const std::string& casePath, const Scene& scene, bool force, bool allowLong) {
  scene.validate();
  requireFewSteps(scene, allowLong);
  StagedDirectory stage(casePath, force);
  const std::string dir = stage.path().string();
  instantiateTemplate(templateRoot() + "/" + toString(scene.solver), dir, templateValues(scene));
  fs::create_directories(dir + "/constant/polyMesh");
  fs::create_directories(dir + "/0");
  throwIfInterrupted(casePath);
  const PolyMesh mesh = periodicSquare(scene.cells, scene.scales.length);
  writePolyMesh(dir + "/constant/polyMesh", mesh, scene.format);
  // Appended rather than templated: a template of one's own (WCTGV_FOAMCASE_DIR) gets them too,
  // and the case check, which compares controlDict with the template, leaves them out.
  const std::string control = dir + "/system/controlDict";
  writeFileAtomic(control,
                  readFile(control) + centreFunctions(computeGeometry(mesh), scene.scales.length));
  throwIfInterrupted(casePath);
  for (const VolField& f : initialFields(scene)) writeVolField(dir + "/0", "0", f, scene.format);
  writeFileAtomic(sceneDictPath(dir), sceneDictText(scene));
  // CASE/CASE.foam: empty, the file ParaView's OpenFOAM reader opens a case by.
  writeFileAtomic(dir + "/" + foamFileName(casePath), "");
  // The last moment a stop leaves no case: after the rename the case is complete.
  throwIfInterrupted(casePath);
  stage.commit();
}

}  // namespace wctgv::foam
