#include "foam/mesh_reader.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "foam/foam_file.hpp"

namespace wctgv::foam {
namespace {

std::vector<Patch> readBoundary(const std::string& path) {
  FoamFile f = FoamFile::open(path);
  Tokenizer& tokens = f.tokens();
  Token t;
  if (!tokens.next(t) || t.kind != Token::Kind::Number)
    throw InputError(f.path(), t.line, "expected the number of patches");
  const long n = static_cast<long>(t.number);
  if (!tokens.next(t) || t.text != "(") throw InputError(f.path(), t.line, "expected '('");
  std::vector<Patch> patches;
  for (long i = 0; i < n; ++i) {
    Token name, open;
    if (!tokens.next(name) || !tokens.next(open) || open.text != "{")
      throw InputError(f.path(), name.line, "expected a patch name and '{'");
    const Dictionary d = Dictionary::parseEntries(tokens, false, open.line);
    Patch p;
    p.name = name.text;
    p.type = d.word("type");
    p.start = static_cast<label>(d.integer("startFace"));
    p.size = static_cast<label>(d.integer("nFaces"));
    if (const auto* e = d.find("neighbourPatch"); e && !e->value.empty())
      p.neighbourPatch = e->value[0].text;
    patches.push_back(std::move(p));
  }
  return patches;
}

}  // namespace

PolyMesh readPolyMesh(const std::string& dir) {
  PolyMesh m;
  {
    FoamFile f = FoamFile::open(dir + "/points");
    m.points = f.readScalars(3, "points");
  }
  {
    FoamFile f = FoamFile::open(dir + "/faces");
    if (f.foamClass() == "faceCompactList") {
      m.faceOffsets = f.readLabels("faces offsets");
      m.faceLabels = f.readLabels("faces labels");
      if (m.faceOffsets.empty() || m.faceOffsets.back() != static_cast<label>(m.faceLabels.size()))
        throw InputError(f.path() + ": faceCompactList offsets do not match its " +
                         std::to_string(m.faceLabels.size()) + " labels");
    } else if (f.foamClass() == "faceList") {
      f.readFaces(m.faceOffsets, m.faceLabels, "faces");
    } else {
      throw InputError(f.path() + ": expected class faceList or faceCompactList, got '" +
                       f.foamClass() + "'");
    }
  }
  {
    FoamFile f = FoamFile::open(dir + "/owner");
    m.owner = f.readLabels("owner");
  }
  {
    FoamFile f = FoamFile::open(dir + "/neighbour");
    m.neighbour = f.readLabels("neighbour");
  }
  m.patches = readBoundary(dir + "/boundary");

  const auto nFaces = m.faceOffsets.size() - 1;
  if (m.owner.size() != nFaces)
    throw InputError(dir + "/owner: " + std::to_string(m.owner.size()) +
                     " entries, expected one per face (" + std::to_string(nFaces) + ")");
  if (m.neighbour.size() > nFaces) throw InputError(dir + "/neighbour: more entries than faces");
  for (label x : m.faceLabels)
    if (x >= m.nPoints())
      throw InputError(dir + "/faces: point label " + std::to_string(x) + " beyond the " +
                       std::to_string(m.nPoints()) + " points");
  label cells = 0;
  for (label c : m.owner) cells = std::max(cells, c + 1);
  for (label c : m.neighbour) cells = std::max(cells, c + 1);
  m.cells = cells;
  for (const Patch& p : m.patches)
    if (p.start < m.nInternalFaces() || p.start + p.size > m.nFaces())
      throw InputError(dir + "/boundary: patch '" + p.name + "' faces [" + std::to_string(p.start) +
                       ", " + std::to_string(p.start + p.size) +
                       ") are outside the boundary faces");
  return m;
}

void requirePeriodic2D(const PolyMesh& m, const std::string& dir) {
  double zmin = 1e300, zmax = -1e300;
  for (std::size_t p = 2; p < m.points.size(); p += 3) {
    zmin = std::min(zmin, m.points[p]);
    zmax = std::max(zmax, m.points[p]);
  }
  const double tol = 1e-9 * std::max(1.0, std::abs(zmax - zmin));
  for (std::size_t p = 2; p < m.points.size(); p += 3)
    if (std::abs(m.points[p] - zmin) > tol && std::abs(m.points[p] - zmax) > tol)
      throw InputError(dir + "/points: the mesh is not 2D: point " + std::to_string(p / 3) +
                       " lies between the front and back planes");
  bool empty = false;
  for (const Patch& p : m.patches) {
    if (p.type == "empty") {
      empty = true;
    } else if (p.type != "cyclic" && p.type != "processor" && p.type != "processorCyclic" &&
               p.size > 0) {
      throw InputError(dir + "/boundary: patch '" + p.name + "' is of type " + p.type +
                       "; the WC-TGV needs a periodic mesh (cyclic patches and one empty patch)");
    }
  }
  if (!empty)
    throw InputError(dir + "/boundary: no empty patch: the mesh is not a 2D OpenFOAM mesh");
}

}  // namespace wctgv::foam
