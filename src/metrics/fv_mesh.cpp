#include "metrics/fv_mesh.hpp"

#include <cmath>
#include <limits>
#include <map>

#include "core/error.hpp"

namespace wctgv::metrics {

FvMesh::FvMesh(const foam::PolyMesh& mesh) : mesh_(mesh), geometry_(foam::computeGeometry(mesh)) {
  const auto nFaces = static_cast<std::size_t>(mesh.nFaces());
  const auto& g = geometry_;
  other_.assign(nFaces, -1);
  weight_.assign(nFaces, 1.0);
  empty_.assign(nFaces, false);
  // OpenFOAM's linear weight of the owner value on face f: the normal distance from the other
  // cell n to its face fn (fn = f inside, the cyclic partner on a periodic face) over the sum.
  auto weight = [&g](std::size_t f, std::size_t o, std::size_t fn, std::size_t n) {
    auto distance = [&g](std::size_t face, std::size_t cell) {
      double d = 0.0;
      for (int k = 0; k < 3; ++k)
        d +=
            g.faceAreas[3 * face + k] * (g.faceCentres[3 * face + k] - g.cellCentres[3 * cell + k]);
      return std::abs(d);
    };
    const double dOwn = distance(f, o), dNei = distance(fn, n);
    return dNei / (dOwn + dNei);
  };
  for (std::size_t f = 0; f < mesh.neighbour.size(); ++f) {
    other_[f] = mesh.neighbour[f];
    weight_[f] = weight(f, static_cast<std::size_t>(mesh.owner[f]), f,
                        static_cast<std::size_t>(mesh.neighbour[f]));
  }
  std::map<std::string, const foam::Patch*> byName;
  for (const auto& p : mesh.patches) byName[p.name] = &p;
  for (const auto& p : mesh.patches) {
    if (p.type == "empty") {
      for (foam::label i = 0; i < p.size; ++i) empty_[static_cast<std::size_t>(p.start + i)] = true;
      continue;
    }
    if (p.type != "cyclic") continue;
    const auto it = byName.find(p.neighbourPatch);
    WCTGV_ASSERT(it != byName.end() && it->second->size == p.size,
                 "cyclic pairs are checked by foam::requirePeriodic2D");
    const foam::Patch& q = *it->second;
    for (foam::label i = 0; i < p.size; ++i) {
      const auto f = static_cast<std::size_t>(p.start + i);
      const auto fq = static_cast<std::size_t>(q.start + i);
      other_[f] = mesh.owner[fq];
      weight_[f] = weight(f, static_cast<std::size_t>(mesh.owner[f]), fq,
                          static_cast<std::size_t>(mesh.owner[fq]));
    }
  }
  for (double v : g.cellVolumes) totalVolume_ += v;
}

std::vector<double> FvMesh::vorticity(const std::vector<double>& uv) const {
  std::vector<double> omega(cells(), 0.0);
  const auto& area = geometry_.faceAreas;
  const std::size_t nInternal = mesh_.neighbour.size();
  for (std::size_t f = 0; f < static_cast<std::size_t>(mesh_.nFaces()); ++f) {
    if (empty_[f]) continue;
    const auto o = static_cast<std::size_t>(mesh_.owner[f]);
    const foam::label other = other_[f];
    const double w = weight_[f];
    const auto n = static_cast<std::size_t>(other < 0 ? mesh_.owner[f] : other);
    const double uf = w * uv[2 * o] + (1.0 - w) * uv[2 * n];
    const double vf = w * uv[2 * o + 1] + (1.0 - w) * uv[2 * n + 1];
    const double flux = area[3 * f] * vf - area[3 * f + 1] * uf;  // (S x U_f)_z
    omega[o] += flux;
    if (f < nInternal) omega[n] -= flux;
  }
  for (std::size_t c = 0; c < cells(); ++c) omega[c] /= geometry_.cellVolumes[c];
  return omega;
}

}  // namespace wctgv::metrics
