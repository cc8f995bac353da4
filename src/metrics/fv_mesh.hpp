// The finite-volume view of a polyMesh the metrics need: OpenFOAM's geometry, and for every face
// the cell on its other side (through the cyclic partner for periodic faces) with OpenFOAM's
// linear interpolation weight, so gradients are the solver's own Gauss gradients.
#pragma once

#include <vector>

#include "foam/mesh.hpp"
#include "foam/mesh_geometry.hpp"

namespace wctgv::metrics {

class FvMesh {
 public:
  explicit FvMesh(const foam::PolyMesh& mesh);

  const foam::PolyMesh& mesh() const { return mesh_; }
  const foam::MeshGeometry& geometry() const { return geometry_; }
  std::size_t cells() const { return static_cast<std::size_t>(mesh_.cells); }
  double volume(std::size_t c) const { return geometry_.cellVolumes[c]; }
  double totalVolume() const { return totalVolume_; }

  // The vorticity dv/dx - du/dy per cell from OpenFOAM's Gauss gradient of the velocity (u, v
  // interleaved, two per cell): sum over faces of S x U_f / V with linearly interpolated U_f.
  // Empty faces carry no flux; faces of non-coupled patches take the cell value.
  std::vector<double> vorticity(const std::vector<double>& uv) const;

 private:
  const foam::PolyMesh& mesh_;
  foam::MeshGeometry geometry_;
  std::vector<foam::label> other_;  // per face: the cell across it, -1 for none
  std::vector<double> weight_;      // per face: weight of the owner value
  std::vector<bool> empty_;         // per face: on an empty patch
  double totalVolume_ = 0.0;
};

}  // namespace wctgv::metrics
