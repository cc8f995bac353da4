// OpenFOAM polyMesh in memory (the layout of constant/polyMesh: points, faces as offsets plus
// flat vertex labels, owner, neighbour, patches), the periodic square of the WC-TGV, and its
// writer in ascii or binary.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "scene/openfoam.hpp"

namespace wctgv::foam {

using label = std::int32_t;  // the toolkit writes label=32 (arch "LSB;label=32;scalar=64")

struct Patch {
  std::string name;
  std::string type;                    // cyclic, empty, patch, wall, processor, ...
  label start = 0;                     // first face
  label size = 0;                      // number of faces
  std::string neighbourPatch;          // cyclic only
  std::array<double, 3> separation{};  // cyclic only: neighbour face centre minus this one
};

struct PolyMesh {
  std::vector<double> points;      // x, y, z per point
  std::vector<label> faceOffsets;  // nFaces + 1 entries into faceLabels
  std::vector<label> faceLabels;
  std::vector<label> owner;      // per face
  std::vector<label> neighbour;  // per internal face
  std::vector<Patch> patches;
  label cells = 0;

  label nPoints() const { return static_cast<label>(points.size() / 3); }
  label nFaces() const { return static_cast<label>(owner.size()); }
  label nInternalFaces() const { return static_cast<label>(neighbour.size()); }
};

// N x N x 1 hexahedra on [0, L]^2 x [0, L/N] (cubic cells): cell (i, j) is j N + i; patches
// left/right and bottom/top as cyclic pairs whose faces match one to one in order, frontAndBack
// empty. Faces are in OpenFOAM's upper-triangular order (internal faces sorted by owner, then
// neighbour), normals from owner to neighbour and out of the domain on patches.
PolyMesh periodicSquare(int n, double length);

// constant/polyMesh/{points, faces, owner, neighbour, boundary} under `polyMeshDir`.
void writePolyMesh(const std::string& polyMeshDir, const PolyMesh& mesh, FoamFormat format);

// The names of the patches in periodicSquare, in order: every field's boundaryField lists them.
const std::vector<std::string>& periodicSquarePatches();

}  // namespace wctgv::foam
