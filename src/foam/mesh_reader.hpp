// constant/polyMesh as OpenFOAM writes it, ascii or binary (faceList or faceCompactList),
// possibly gzip-compressed; any polyhedral mesh.
#pragma once

#include <string>

#include "foam/mesh.hpp"

namespace wctgv::foam {

// InputError naming the file and what is wrong; IoError when a file is missing.
PolyMesh readPolyMesh(const std::string& polyMeshDir);

// InputError unless the mesh is one cell thick in z with an empty patch front and back, and every
// other boundary face is on a cyclic (or processor) patch: the WC-TGV's periodic square.
void requirePeriodic2D(const PolyMesh& mesh, const std::string& polyMeshDir);

}  // namespace wctgv::foam
