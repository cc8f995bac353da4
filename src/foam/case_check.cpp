#include "foam/case_check.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "foam/case_writer.hpp"
#include "foam/dictionary.hpp"
#include "foam/mesh_geometry.hpp"

namespace wctgv::foam {
namespace {

// How messages name the scene the case is checked against.
std::string sceneName(const CheckOptions& options) {
  return "the scene (" + options.sceneSource + ")";
}

struct Context {
  const Scene& scene;
  const CheckOptions& options;
  std::string casePath;
  std::vector<std::string> warnings;

  std::string scene_() const { return sceneName(options); }
  void report(bool error, const std::string& message) {
    if (error) throw InputError(message);
    warnings.push_back(message);
  }
};

std::string text(const std::vector<Token>& tokens) {
  std::string s;
  for (const Token& t : tokens) s += (s.empty() ? "" : " ") + printable(t.text);
  return s.empty() ? "nothing" : s;
}

bool sameNumber(double a, double b, double scale = 0) {
  return std::abs(a - b) <= 1e-9 * std::max({std::abs(a), std::abs(b), scale}) || a == b;
}

// The scale an entry's value is compared on: its own, except for adiabaticPerfectFluid's B,
// which enters only as B + p (rho0/psi - p0, a difference that cancels to 0 for p0 = rho0/psi).
double scaleOf(const Dictionary& expected, const std::string& key) {
  if (key != "B") return 0;
  const auto* p0 = expected.find("p0");
  return p0 && p0->value.size() == 1 && p0->value[0].kind == Token::Kind::Number
             ? std::abs(p0->value[0].number)
             : 0;
}

// A single number the solver reads may be written with a name and dimensions before it (the old
// "mu mu [1 -1 -1 0 0 0 0] 0.01;"): its last token is the value.
bool sameValue(const std::vector<Token>& expected, const std::vector<Token>& actual, double scale) {
  if (expected.size() == 1 && expected[0].kind == Token::Kind::Number)
    return !actual.empty() && actual.back().kind == Token::Kind::Number &&
           sameNumber(actual.back().number, expected[0].number, scale);
  if (expected.size() != actual.size()) return false;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Token &e = expected[i], &a = actual[i];
    if (e.kind == Token::Kind::Number
            ? a.kind != Token::Kind::Number || !sameNumber(e.number, a.number)
            : e.text != a.text)
      return false;
  }
  return true;
}

// Every entry of `expected` (the template instantiated for the scene) in `actual`, recursively.
void compareDict(Context& cx, const Dictionary& expected, const Dictionary& actual,
                 const std::string& prefix, bool error) {
  for (const auto& e : expected.entries()) {
    if (e.key == "FoamFile") continue;
    const std::string path = prefix + e.key;
    const Dictionary::Entry* a = actual.find(e.key);
    if (!a) {
      cx.report(error, actual.file() + ":" + std::to_string(actual.line()) + ": missing entry '" +
                           path + "'; " + cx.scene_() + " gives " +
                           (e.dict ? std::string("a dictionary") : text(e.value)));
      continue;
    }
    const std::string at =
        actual.file() + ":" + std::to_string(a->line) + ": entry '" + path + "': ";
    if (e.dict) {
      if (!a->dict)
        cx.report(error, at + text(a->value) + ", but " + cx.scene_() + " gives a dictionary");
      else
        compareDict(cx, *e.dict, *a->dict, path + "/", error);
    } else if (a->dict) {
      cx.report(error, at + "a dictionary, but " + cx.scene_() + " gives " + text(e.value));
    } else if (!sameValue(e.value, a->value, scaleOf(expected, e.key))) {
      cx.report(error, at + text(a->value) + ", but " + cx.scene_() + " gives " + text(e.value));
    }
  }
}

// constant/* and system/controlDict against the scene's template, instantiated as init does.
void checkTemplateFiles(Context& cx, bool constant, bool control) {
  const std::string templateDir = templateRoot() + "/" + toString(cx.scene.solver);
  const auto values = templateValues(cx.scene);
  std::error_code ec;
  if (!fs::is_directory(templateDir, ec))
    throw IoError(templateDir + ": template case not found (set WCTGV_FOAMCASE_DIR)");
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(templateDir))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), templateDir));
  std::sort(files.begin(), files.end());
  for (const fs::path& rel : files) {
    const bool isConstant = rel.begin()->string() == "constant";
    const bool isControl = rel == fs::path("system/controlDict");
    if (!(isConstant && constant) && !(isControl && control)) continue;
    const std::string templateFile = (fs::path(templateDir) / rel).string();
    const Dictionary expected = Dictionary::parse(
        instantiateText(readFile(templateFile), templateFile, values), templateFile);
    const Dictionary actual = Dictionary::read(cx.casePath + "/" + rel.string());
    compareDict(cx, expected, actual, "", isConstant);
  }
}

void checkMesh(Context& cx, const PolyMesh& mesh) {
  const std::string dir = cx.casePath + "/constant/polyMesh";
  const long n = cx.scene.cells;
  const long side = std::lround(std::sqrt(static_cast<double>(mesh.cells)));
  if (mesh.cells != n * n)
    throw InputError(dir + ": " + std::to_string(mesh.cells) + " cells" +
                     (side * side == mesh.cells
                          ? " (" + std::to_string(side) + "x" + std::to_string(side) + ")"
                          : std::string(" (not an N x N lattice)")) +
                     ", but " + cx.scene_() + " has cells " + std::to_string(n) + " (" +
                     std::to_string(n * n) + " cells)");

  const double L = cx.scene.scales.length, h = L / static_cast<double>(n);
  const double tol = 1e-9 * L;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t p = 0; p < mesh.points.size(); ++p) {
    lo[p % 3] = std::min(lo[p % 3], mesh.points[p]);
    hi[p % 3] = std::max(hi[p % 3], mesh.points[p]);
  }
  for (int d = 0; d < 2; ++d)
    if (std::abs(lo[d]) > tol || std::abs(hi[d] - L) > tol)
      throw InputError(dir + "/points: the domain is [" + shortestText(lo[0]) + ", " +
                       shortestText(hi[0]) + "] x [" + shortestText(lo[1]) + ", " +
                       shortestText(hi[1]) + "], but " + cx.scene_() + " has length " +
                       shortestText(L) + " (the square [0, " + shortestText(L) + "]^2)");

  // N^2 cells of volume h^2 dz centred on distinct lattice points tile the square uniformly.
  const MeshGeometry g = computeGeometry(mesh);
  const double volume = h * h * (hi[2] - lo[2]);
  std::vector<bool> seen(static_cast<std::size_t>(n * n), false);
  for (std::size_t c = 0; c < static_cast<std::size_t>(mesh.cells); ++c) {
    const double x = g.cellCentres[3 * c] / h - 0.5, y = g.cellCentres[3 * c + 1] / h - 0.5;
    const long i = std::lround(x), j = std::lround(y);
    const bool onLattice = std::abs(x - static_cast<double>(i)) < 1e-6 &&
                           std::abs(y - static_cast<double>(j)) < 1e-6 && i >= 0 && i < n &&
                           j >= 0 && j < n && !seen[static_cast<std::size_t>(j * n + i)];
    if (!onLattice || std::abs(g.cellVolumes[c] - volume) > 1e-9 * volume)
      throw InputError(dir + ": cell " + std::to_string(c) + " (centre " +
                       shortestText(g.cellCentres[3 * c]) + ", " +
                       shortestText(g.cellCentres[3 * c + 1]) + ", volume " +
                       shortestText(g.cellVolumes[c]) + ") is not a cell of the uniform " +
                       std::to_string(n) + "x" + std::to_string(n) + " lattice of " + cx.scene_() +
                       " (cell size " + shortestText(h) + ")");
    seen[static_cast<std::size_t>(j * n + i)] = true;
  }

  for (const Patch& p : mesh.patches) {
    if (p.type != "cyclic") continue;
    const auto q = std::find_if(mesh.patches.begin(), mesh.patches.end(),
                                [&p](const Patch& o) { return o.name == p.neighbourPatch; });
    if (q == mesh.patches.end() || q->size != p.size) continue;  // requirePeriodic2D's message
    for (label k = 0; k < p.size; ++k) {
      const auto a = static_cast<std::size_t>(p.start + k),
                 b = static_cast<std::size_t>(q->start + k);
      const double dx = g.faceCentres[3 * b] - g.faceCentres[3 * a],
                   dy = g.faceCentres[3 * b + 1] - g.faceCentres[3 * a + 1];
      const bool across = (std::abs(std::abs(dx) - L) <= tol && std::abs(dy) <= tol) ||
                          (std::abs(std::abs(dy) - L) <= tol && std::abs(dx) <= tol);
      if (!across)
        throw InputError(dir + "/boundary: cyclic patch '" + p.name + "' face " +
                         std::to_string(k) + " and its partner on '" + q->name + "' are (" +
                         shortestText(dx) + ", " + shortestText(dy) +
                         ") apart, not one domain length (" + shortestText(L) + ") across");
    }
  }
}

void checkInitialFields(Context& cx, const CaseReader& reader) {
  const TimeDir* zero = zeroTime(reader);
  if (!zero)
    throw IoError(cx.casePath +
                  "/0: no initial fields, where the scene's initial state is checked (`wctgv "
                  "init` writes them)");
  if (const auto difference = initialFieldsDiffer(reader, *zero, cx.scene, cx.options))
    throw InputError(*difference);
}

}  // namespace

std::optional<std::string> initialFieldsDiffer(const CaseReader& reader, const TimeDir& zero,
                                               const Scene& scene, const CheckOptions& options) {
  for (const VolField& e : initialFields(scene)) {
    const FieldFile a = reader.field(zero, e.name);
    const auto k = static_cast<std::size_t>(e.components);
    if (a.components != e.components)
      return a.file + ": " + std::to_string(a.components) + " components, but the scene's " +
             e.name + " has " + std::to_string(k);
    std::vector<double> expected = e.values;
    if (expected.empty())
      for (std::size_t c = 0; c < a.size(); ++c)
        expected.insert(expected.end(), e.uniform.begin(), e.uniform.end());
    double largest = 0;
    for (double v : expected) largest = std::max(largest, std::abs(v));
    const double tol = 1e-12 * largest;
    for (std::size_t i = 0; i < expected.size(); ++i)
      if (!(std::abs(a.values[i] - expected[i]) <= tol))
        return a.file + ": internalField cell " + std::to_string(i / k) +
               (k > 1 ? " component " + std::to_string(i % k) : std::string()) + ": " +
               shortestText(a.values[i]) + ", but the initial state of " + sceneName(options) +
               " (" + analytic::toString(scene.initialState) + ", cellValue " +
               toString(scene.cellValue) + ") gives " + shortestText(expected[i]);
  }
  return std::nullopt;
}

const TimeDir* zeroTime(const CaseReader& reader) {
  const auto& times = reader.times();
  const auto zero =
      std::find_if(times.begin(), times.end(), [](const TimeDir& t) { return t.value == 0.0; });
  return zero == times.end() ? nullptr : &*zero;
}

std::vector<std::string> checkCase(const CaseReader& reader, const Scene& scene,
                                   const CheckOptions& options) {
  Context cx{scene, options, reader.path(), {}};
  checkMesh(cx, reader.mesh());
  checkTemplateFiles(cx, true, false);
  if (options.fromDict) {
    checkInitialFields(cx, reader);
    checkTemplateFiles(cx, false, true);
  }
  return cx.warnings;
}

}  // namespace wctgv::foam
