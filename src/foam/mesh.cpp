#include "foam/mesh.hpp"

#include "core/error.hpp"
#include "foam/format.hpp"
#include "foam/output_file.hpp"

namespace wctgv::foam {

const std::vector<std::string>& periodicSquarePatches() {
  static const std::vector<std::string> names = {"left", "right", "bottom", "top", "frontAndBack"};
  return names;
}

PolyMesh periodicSquare(int n, double length) {
  WCTGV_ASSERT(n >= 1, "mesh needs at least one cell a side");
  PolyMesh m;
  const label N = n, P = N + 1, layer = P * P;
  const double h = length / n;
  m.cells = N * N;
  m.points.resize(static_cast<std::size_t>(2 * layer) * 3);
  for (label k = 0; k < 2; ++k)
    for (label j = 0; j < P; ++j)
      for (label i = 0; i < P; ++i) {
        const std::size_t p = static_cast<std::size_t>(k * layer + j * P + i) * 3;
        m.points[p] = i == N ? length : i * h;  // exact ends so cyclic faces match exactly
        m.points[p + 1] = j == N ? length : j * h;
        m.points[p + 2] = k * h;
      }
  auto pt = [P, layer](label i, label j, label k) { return k * layer + j * P + i; };

  const std::size_t nInternal = static_cast<std::size_t>(2 * N * (N - 1));
  const std::size_t nFaces = nInternal + static_cast<std::size_t>(4 * N + 2 * N * N);
  m.faceOffsets.reserve(nFaces + 1);
  m.faceLabels.reserve(4 * nFaces);
  m.owner.reserve(nFaces);
  m.neighbour.reserve(nInternal);
  m.faceOffsets.push_back(0);
  auto face = [&m](label a, label b, label c, label d, label own) {
    m.faceLabels.insert(m.faceLabels.end(), {a, b, c, d});
    m.faceOffsets.push_back(static_cast<label>(m.faceLabels.size()));
    m.owner.push_back(own);
  };

  // Internal faces, by owner: the +x face (to c + 1) before the +y face (to c + N).
  for (label j = 0; j < N; ++j)
    for (label i = 0; i < N; ++i) {
      const label c = j * N + i;
      if (i < N - 1) {  // normal +x
        face(pt(i + 1, j, 0), pt(i + 1, j + 1, 0), pt(i + 1, j + 1, 1), pt(i + 1, j, 1), c);
        m.neighbour.push_back(c + 1);
      }
      if (j < N - 1) {  // normal +y
        face(pt(i, j + 1, 0), pt(i, j + 1, 1), pt(i + 1, j + 1, 1), pt(i + 1, j + 1, 0), c);
        m.neighbour.push_back(c + N);
      }
    }
  auto patch = [&m](const char* name, const char* type, const char* nbr, double sx, double sy) {
    Patch p;
    p.name = name;
    p.type = type;
    p.neighbourPatch = nbr;
    p.separation = {sx, sy, 0.0};
    p.start = m.nFaces();
    return p;
  };
  auto close = [&m](Patch p) {
    p.size = m.nFaces() - p.start;
    m.patches.push_back(std::move(p));
  };
  Patch left = patch("left", "cyclic", "right", length, 0.0);  // normal -x
  for (label j = 0; j < N; ++j)
    face(pt(0, j, 0), pt(0, j, 1), pt(0, j + 1, 1), pt(0, j + 1, 0), j * N);
  close(left);
  Patch right = patch("right", "cyclic", "left", -length, 0.0);  // normal +x
  for (label j = 0; j < N; ++j)
    face(pt(N, j, 0), pt(N, j + 1, 0), pt(N, j + 1, 1), pt(N, j, 1), j * N + N - 1);
  close(right);
  Patch bottom = patch("bottom", "cyclic", "top", 0.0, length);  // normal -y
  for (label i = 0; i < N; ++i) face(pt(i, 0, 0), pt(i + 1, 0, 0), pt(i + 1, 0, 1), pt(i, 0, 1), i);
  close(bottom);
  Patch top = patch("top", "cyclic", "bottom", 0.0, -length);  // normal +y
  for (label i = 0; i < N; ++i)
    face(pt(i, N, 0), pt(i, N, 1), pt(i + 1, N, 1), pt(i + 1, N, 0), (N - 1) * N + i);
  close(top);
  Patch empty = patch("frontAndBack", "empty", "", 0.0, 0.0);
  for (label j = 0; j < N; ++j)  // back, normal -z
    for (label i = 0; i < N; ++i)
      face(pt(i, j, 0), pt(i, j + 1, 0), pt(i + 1, j + 1, 0), pt(i + 1, j, 0), j * N + i);
  for (label j = 0; j < N; ++j)  // front, normal +z
    for (label i = 0; i < N; ++i)
      face(pt(i, j, 1), pt(i + 1, j, 1), pt(i + 1, j + 1, 1), pt(i, j + 1, 1), j * N + i);
  close(empty);
  WCTGV_ASSERT(m.faceOffsets.size() == nFaces + 1, "face count");
  return m;
}

namespace {

std::string note(const PolyMesh& m) {
  return "nPoints:" + std::to_string(m.nPoints()) + "  nCells:" + std::to_string(m.cells) +
         "  nFaces:" + std::to_string(m.nFaces()) +
         "  nInternalFaces:" + std::to_string(m.nInternalFaces());
}

void writeLabels(OutputFile& f, const std::vector<label>& v, bool binary) {
  f.label(static_cast<std::int64_t>(v.size()));
  f.text("\n(");
  if (binary) {
    f.raw(v.data(), v.size() * sizeof(label));
  } else {
    f.put('\n');
    for (label x : v) {
      f.label(x);
      f.put('\n');
    }
  }
  f.text(")\n");
}

void labelListFile(const std::string& path, const char* object, const PolyMesh& m,
                   const std::vector<label>& v, bool binary) {
  OutputFile f(path);
  f.text(header("labelList", "constant/polyMesh", object, binary ? "binary" : "ascii", note(m)));
  writeLabels(f, v, binary);
  f.close();
}

}  // namespace

void writePolyMesh(const std::string& dir, const PolyMesh& m, FoamFormat format) {
  const bool binary = format == FoamFormat::Binary;
  const std::string fmt = binary ? "binary" : "ascii";
  {
    OutputFile f(dir + "/points");
    f.text(header("vectorField", "constant/polyMesh", "points", fmt));
    f.label(m.nPoints());
    f.text("\n(");
    if (binary) {
      f.raw(m.points.data(), m.points.size() * sizeof(double));
    } else {
      f.put('\n');
      for (std::size_t p = 0; p < m.points.size(); p += 3) {
        f.put('(');
        f.number(m.points[p]);
        f.put(' ');
        f.number(m.points[p + 1]);
        f.put(' ');
        f.number(m.points[p + 2]);
        f.text(")\n");
      }
    }
    f.text(")\n");
    f.close();
  }
  {
    // Binary faces are a faceCompactList (offsets, then the flat labels), as OpenFOAM writes.
    OutputFile f(dir + "/faces");
    f.text(header(binary ? "faceCompactList" : "faceList", "constant/polyMesh", "faces", fmt));
    if (binary) {
      writeLabels(f, m.faceOffsets, true);
      writeLabels(f, m.faceLabels, true);
    } else {
      f.label(m.nFaces());
      f.text("\n(\n");
      for (std::size_t i = 0; i + 1 < m.faceOffsets.size(); ++i) {
        const label a = m.faceOffsets[i], b = m.faceOffsets[i + 1];
        f.label(b - a);
        f.put('(');
        for (label k = a; k < b; ++k) {
          if (k > a) f.put(' ');
          f.label(m.faceLabels[static_cast<std::size_t>(k)]);
        }
        f.text(")\n");
      }
      f.text(")\n");
    }
    f.close();
  }
  labelListFile(dir + "/owner", "owner", m, m.owner, binary);
  labelListFile(dir + "/neighbour", "neighbour", m, m.neighbour, binary);
  {
    OutputFile f(dir + "/boundary");
    f.text(header("polyBoundaryMesh", "constant/polyMesh", "boundary", "ascii"));
    f.label(static_cast<std::int64_t>(m.patches.size()));
    f.text("\n(\n");
    for (const Patch& p : m.patches) {
      f.text("    " + p.name + "\n    {\n        type            " + p.type + ";\n");
      if (p.type == "cyclic" || p.type == "empty")
        f.text("        inGroups        1(" + p.type + ");\n");
      f.text("        nFaces          " + std::to_string(p.size) + ";\n");
      f.text("        startFace       " + std::to_string(p.start) + ";\n");
      if (p.type == "cyclic") {
        f.text("        matchTolerance  0.0001;\n");
        f.text("        neighbourPatch  " + p.neighbourPatch + ";\n");
        f.text("        transform       translational;\n");
        f.text("        separationVector (" + number(p.separation[0]) + " " +
               number(p.separation[1]) + " " + number(p.separation[2]) + ");\n");
      }
      f.text("    }\n");
    }
    f.text(")\n");
    f.close();
  }
}

}  // namespace wctgv::foam
