#include <gtest/gtest.h>

#include <cmath>

#include "foam/mesh.hpp"
#include "foam/mesh_geometry.hpp"

namespace wctgv::foam {
namespace {

TEST(PeriodicSquare, CountsAndOrdering) {
  const int n = 7;
  const PolyMesh m = periodicSquare(n, 2.0);
  EXPECT_EQ(m.cells, n * n);
  EXPECT_EQ(m.nPoints(), 2 * (n + 1) * (n + 1));
  EXPECT_EQ(m.nInternalFaces(), 2 * n * (n - 1));
  EXPECT_EQ(m.nFaces(), 2 * n * (n - 1) + 4 * n + 2 * n * n);
  ASSERT_EQ(m.patches.size(), 5u);
  label expectedStart = m.nInternalFaces();
  for (const Patch& p : m.patches) {
    EXPECT_EQ(p.start, expectedStart) << p.name;
    expectedStart += p.size;
  }
  EXPECT_EQ(expectedStart, m.nFaces());
  // Upper-triangular: owner < neighbour, owners non-decreasing, neighbours increasing per owner.
  for (label f = 0; f < m.nInternalFaces(); ++f) {
    EXPECT_LT(m.owner[f], m.neighbour[f]);
    if (f > 0) {
      EXPECT_LE(m.owner[f - 1], m.owner[f]);
      if (m.owner[f - 1] == m.owner[f]) {
        EXPECT_LT(m.neighbour[f - 1], m.neighbour[f]);
      }
    }
  }
}

TEST(PeriodicSquare, VolumesCentresAndNormals) {
  const int n = 8;
  const double L = 2.0, h = L / n;
  const PolyMesh m = periodicSquare(n, L);
  const MeshGeometry g = computeGeometry(m);
  double total = 0.0;
  for (int c = 0; c < m.cells; ++c) {
    total += g.cellVolumes[c];
    EXPECT_NEAR(g.cellVolumes[c], h * h * h, 1e-15);
    EXPECT_NEAR(g.cellCentres[3 * c], ((c % n) + 0.5) * h, 1e-14);
    EXPECT_NEAR(g.cellCentres[3 * c + 1], ((c / n) + 0.5) * h, 1e-14);
  }
  // The domain is L x L, one cell (h) deep.
  EXPECT_NEAR(total, L * L * h, 1e-13);
  // Internal face normals point from owner to neighbour.
  for (label f = 0; f < m.nInternalFaces(); ++f) {
    double d = 0.0;
    for (int k = 0; k < 3; ++k)
      d += g.faceAreas[3 * f + k] *
           (g.cellCentres[3 * m.neighbour[f] + k] - g.cellCentres[3 * m.owner[f] + k]);
    EXPECT_GT(d, 0.0);
  }
  // The faces of the closed boundary sum to a zero area vector.
  double s[3] = {0, 0, 0};
  for (label f = m.nInternalFaces(); f < m.nFaces(); ++f)
    for (int k = 0; k < 3; ++k) s[k] += g.faceAreas[3 * f + k];
  for (double x : s) EXPECT_NEAR(x, 0.0, 1e-14);
}

TEST(PeriodicSquare, CyclicPairsMatchFaceByFace) {
  const int n = 6;
  const double L = 1.5;
  const PolyMesh m = periodicSquare(n, L);
  const MeshGeometry g = computeGeometry(m);
  auto find = [&m](const std::string& name) -> const Patch& {
    for (const Patch& p : m.patches)
      if (p.name == name) return p;
    throw std::runtime_error("no patch " + name);
  };
  for (const auto& [a, b] : {std::pair{"left", "right"}, std::pair{"bottom", "top"}}) {
    const Patch& pa = find(a);
    const Patch& pb = find(b);
    ASSERT_EQ(pa.size, pb.size);
    EXPECT_EQ(pa.neighbourPatch, pb.name);
    EXPECT_EQ(pb.neighbourPatch, pa.name);
    for (label i = 0; i < pa.size; ++i) {
      const label fa = pa.start + i, fb = pb.start + i;
      for (int k = 0; k < 3; ++k) {
        // Neighbour face centre = this face centre + separation, exactly.
        EXPECT_DOUBLE_EQ(g.faceCentres[3 * fb + k], g.faceCentres[3 * fa + k] + pa.separation[k]);
        // Opposite outward normals of equal area.
        EXPECT_DOUBLE_EQ(g.faceAreas[3 * fa + k], -g.faceAreas[3 * fb + k]);
      }
    }
  }
}

}  // namespace
}  // namespace wctgv::foam
