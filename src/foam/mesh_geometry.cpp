#include "foam/mesh_geometry.hpp"

#include <cmath>

namespace wctgv::foam {
namespace {

struct V3 {
  double x, y, z;
};
inline V3 operator+(V3 a, V3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V3 operator-(V3 a, V3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V3 operator*(double s, V3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline double dot(V3 a, V3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(V3 a, V3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 load(const std::vector<double>& v, std::size_t i) {
  return {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
}
inline void store(std::vector<double>& v, std::size_t i, V3 a) {
  v[3 * i] = a.x;
  v[3 * i + 1] = a.y;
  v[3 * i + 2] = a.z;
}
constexpr double kVSmall = 1e-300;

}  // namespace

MeshGeometry computeGeometry(const PolyMesh& m) {
  MeshGeometry g;
  const auto nFaces = static_cast<std::size_t>(m.nFaces());
  const auto nCells = static_cast<std::size_t>(m.cells);
  g.faceCentres.resize(3 * nFaces);
  g.faceAreas.resize(3 * nFaces);
  const auto faces = static_cast<long>(nFaces);
#pragma omp parallel for schedule(static)
  for (long fl = 0; fl < faces; ++fl) {
    const auto f = static_cast<std::size_t>(fl);
    const auto a = static_cast<std::size_t>(m.faceOffsets[f]);
    const auto b = static_cast<std::size_t>(m.faceOffsets[f + 1]);
    const std::size_t n = b - a;
    auto p = [&](std::size_t k) {
      return load(m.points, static_cast<std::size_t>(m.faceLabels[a + k % n]));
    };
    if (n == 3) {
      store(g.faceCentres, f, (1.0 / 3.0) * (p(0) + p(1) + p(2)));
      store(g.faceAreas, f, 0.5 * cross(p(1) - p(0), p(2) - p(0)));
      continue;
    }
    V3 est{0, 0, 0};
    for (std::size_t k = 0; k < n; ++k) est = est + p(k);
    est = (1.0 / static_cast<double>(n)) * est;
    V3 sumN{0, 0, 0}, sumAc{0, 0, 0};
    double sumA = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const V3 c = p(k) + p(k + 1) + est;
      const V3 nk = cross(p(k + 1) - p(k), est - p(k));
      const double ak = std::sqrt(dot(nk, nk));
      sumN = sumN + nk;
      sumA += ak;
      sumAc = sumAc + ak * c;
    }
    store(g.faceCentres, f, sumA < kVSmall ? est : (1.0 / (3.0 * sumA)) * sumAc);
    store(g.faceAreas, f, 0.5 * sumN);
  }

  // Cell centre estimate: the average of its face centres.
  std::vector<double> est(3 * nCells, 0.0);
  std::vector<int> nCellFaces(nCells, 0);
  auto addFace = [&](std::size_t c, std::size_t f) {
    for (int d = 0; d < 3; ++d) est[3 * c + d] += g.faceCentres[3 * f + d];
    ++nCellFaces[c];
  };
  for (std::size_t f = 0; f < nFaces; ++f) addFace(static_cast<std::size_t>(m.owner[f]), f);
  for (std::size_t f = 0; f < m.neighbour.size(); ++f)
    addFace(static_cast<std::size_t>(m.neighbour[f]), f);
  for (std::size_t c = 0; c < nCells; ++c)
    for (int d = 0; d < 3; ++d) est[3 * c + d] /= nCellFaces[c];

  g.cellCentres.assign(3 * nCells, 0.0);
  g.cellVolumes.assign(nCells, 0.0);
  auto pyramid = [&](std::size_t c, std::size_t f, double sign) {
    const V3 fc = load(g.faceCentres, f), ce = load(est, c);
    const double vol3 = sign * dot(load(g.faceAreas, f), fc - ce);
    const V3 pc = 0.75 * fc + 0.25 * ce;
    store(g.cellCentres, c, load(g.cellCentres, c) + vol3 * pc);
    g.cellVolumes[c] += vol3;
  };
  for (std::size_t f = 0; f < nFaces; ++f) pyramid(static_cast<std::size_t>(m.owner[f]), f, 1.0);
  for (std::size_t f = 0; f < m.neighbour.size(); ++f)
    pyramid(static_cast<std::size_t>(m.neighbour[f]), f, -1.0);
  for (std::size_t c = 0; c < nCells; ++c) {
    const double v = g.cellVolumes[c];
    store(g.cellCentres, c,
          std::abs(v) > kVSmall ? (1.0 / v) * load(g.cellCentres, c) : load(est, c));
    g.cellVolumes[c] = v / 3.0;
  }
  return g;
}

}  // namespace wctgv::foam
