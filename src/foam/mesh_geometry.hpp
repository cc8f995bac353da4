// Face and cell geometry computed as OpenFOAM's primitiveMesh does (face centres and area vectors
// from triangles about the point average; cell centres and volumes from face-area-weighted
// pyramids), so metrics weight cells exactly as the solver does, on any polyhedral mesh.
#pragma once

#include <vector>

#include "foam/mesh.hpp"

namespace wctgv::foam {

struct MeshGeometry {
  std::vector<double> faceCentres;  // 3 per face
  std::vector<double> faceAreas;    // 3 per face: area vector, owner to neighbour / outward
  std::vector<double> cellCentres;  // 3 per cell
  std::vector<double> cellVolumes;  // 1 per cell
};

MeshGeometry computeGeometry(const PolyMesh& mesh);

}  // namespace wctgv::foam
