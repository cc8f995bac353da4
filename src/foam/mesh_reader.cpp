#include "foam/mesh_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.hpp"
#include "core/text.hpp"
#include "foam/foam_file.hpp"

namespace wctgv::foam {
namespace {

std::vector<Patch> readBoundary(const std::string& path) {
  FoamFile f = FoamFile::open(path);
  Tokenizer& tokens = f.tokens();
  Token t;
  if (!tokens.next(t) || t.kind != Token::Kind::Number || t.number < 0 || t.number > 1e6 ||
      t.number != std::floor(t.number))
    throw InputError(f.path(), t.line, "expected the number of patches, got '" + t.text + "'");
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
    const long start = d.integer("startFace"), size = d.integer("nFaces");
    if (start < 0 || start > 2147483647L)
      throw InputError(where(d, d.require("startFace")) + "expected a face index in [0, 2^31)");
    if (size < 0 || size > 2147483647L - start)
      throw InputError(where(d, d.require("nFaces")) + "expected a face count >= 0 within 2^31");
    p.start = static_cast<label>(start);
    p.size = static_cast<label>(size);
    if (const auto* e = d.find("neighbourPatch"); e && !e->value.empty())
      p.neighbourPatch = e->value[0].text;
    patches.push_back(std::move(p));
  }
  if (!tokens.next(t) || t.text != ")")
    throw InputError(f.path(), t.line,
                     "expected ')' after " + std::to_string(n) + " patches, got '" + t.text + "'");
  return patches;
}

}  // namespace

PolyMesh readPolyMesh(const std::string& dir) {
  PolyMesh m;
  {
    FoamFile f = FoamFile::open(dir + "/points");
    m.points = f.readScalars(3, "points");
    // A NaN or Inf coordinate would pass every later check and poison the geometry.
    for (std::size_t i = 0; i < m.points.size(); ++i)
      if (!std::isfinite(m.points[i]))
        throw InputError(f.path() + ": point " + std::to_string(i / 3) + " has the coordinate " +
                         shortestText(m.points[i]) + ", expected a finite number");
  }
  {
    FoamFile f = FoamFile::open(dir + "/faces");
    if (f.foamClass() == "faceCompactList") {
      m.faceOffsets = f.readLabels("faces offsets");
      m.faceLabels = f.readLabels("faces labels");
      if (m.faceOffsets.empty() || m.faceOffsets.front() != 0 ||
          m.faceOffsets.back() != static_cast<label>(m.faceLabels.size()))
        throw InputError(f.path() + ": faceCompactList offsets must run from 0 to its " +
                         std::to_string(m.faceLabels.size()) + " labels");
      for (std::size_t i = 1; i < m.faceOffsets.size(); ++i)
        if (m.faceOffsets[i] - m.faceOffsets[i - 1] < 3)
          throw InputError(f.path() + ": face " + std::to_string(i - 1) + " has " +
                           std::to_string(m.faceOffsets[i] - m.faceOffsets[i - 1]) +
                           " vertices in the faceCompactList offsets, expected at least 3");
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
  // Cell count in 64 bits (a label of 2^31 - 1 must not wrap), then every cell must own or
  // neighbour at least four faces: a gap in the labels is a corrupt mesh, not an empty cell.
  std::int64_t cells = 0;
  const char* largestIn = "owner";  // the file with the largest cell label, for the message
  for (label c : m.owner) cells = std::max<std::int64_t>(cells, std::int64_t(c) + 1);
  for (label c : m.neighbour)
    if (std::int64_t(c) + 1 > cells) {
      cells = std::int64_t(c) + 1;
      largestIn = "neighbour";
    }
  if (cells > static_cast<std::int64_t>(nFaces))
    throw InputError(dir + "/" + largestIn + ": cell label " + std::to_string(cells - 1) +
                     " implies more cells than the " + std::to_string(nFaces) + " faces can bound");
  std::vector<std::uint8_t> faceCount(static_cast<std::size_t>(cells), 0);
  auto count = [&faceCount](label c) {
    auto& k = faceCount[static_cast<std::size_t>(c)];
    if (k < 255) ++k;
  };
  for (label c : m.owner) count(c);
  for (label c : m.neighbour) count(c);
  for (std::size_t c = 0; c < faceCount.size(); ++c)
    if (faceCount[c] < 4)
      throw InputError(dir + "/owner: cell " + std::to_string(c) + " has " +
                       std::to_string(faceCount[c]) + " faces, expected at least 4");
  m.cells = static_cast<label>(cells);
  for (const Patch& p : m.patches)
    if (p.start < m.nInternalFaces() || std::int64_t(p.start) + p.size > m.nFaces())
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
    if (p.type == "cyclic") {
      const auto partner = std::find_if(m.patches.begin(), m.patches.end(), [&p](const Patch& q) {
        return q.name == p.neighbourPatch;
      });
      if (partner == m.patches.end() || partner->size != p.size)
        throw InputError(dir + "/boundary: cyclic patch '" + p.name + "' (" +
                         std::to_string(p.size) + " faces) has no neighbourPatch '" +
                         p.neighbourPatch + "' of as many faces");
    }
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
