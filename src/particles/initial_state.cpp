#include "particles/initial_state.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "sph/lattice.hpp"
#include "sph/solution.hpp"

namespace wctgv::particles {
namespace {


struct Fields {
  std::vector<double> x, y, u, v, p, rho, mass, volume, h;
};

Frame toFrame(Fields f, const Scales& s, bool dimensional, const char* source) {
  if (dimensional) {
    const double massScale = s.density * s.length * s.length, areaScale = s.length * s.length;
    for (std::size_t i = 0; i < f.x.size(); ++i) {
      f.x[i] = s.toLength(f.x[i]);
      f.y[i] = s.toLength(f.y[i]);
      f.u[i] = s.toVelocity(f.u[i]);
      f.v[i] = s.toVelocity(f.v[i]);
      f.p[i] = s.toPressure(f.p[i]);
      f.rho[i] = s.toDensity(f.rho[i]);
      f.mass[i] *= massScale;
      f.volume[i] *= areaScale;
      f.h[i] = s.toLength(f.h[i]);
    }
  }
  Frame frame;
  frame.source = source;
  frame.time = dimensional ? s.toTime(0.0) : 0.0;
  frame.count = f.x.size();
  auto put = [&](const char* name, std::vector<double>& values) {
    frame.arrays[name] = Array{1, std::move(values)};
  };
  put("x", f.x);
  put("y", f.y);
  put("u", f.u);
  put("v", f.v);
  put("p", f.p);
  put("rho", f.rho);
  put("mass", f.mass);
  put("volume", f.volume);
  put("h", f.h);
  return frame;
}

void resizeAll(Fields& f, std::size_t n) {
  for (auto* a : {&f.x, &f.y, &f.u, &f.v, &f.p, &f.rho, &f.mass, &f.volume, &f.h}) a->resize(n);
}

}  // namespace

Frame latticeState(const Scene& scene, const ExportOptions& o) {
  scene.validate();
  if (!(o.perturb >= 0.0 && o.perturb < 0.5))
    throw UsageError("--perturb " + shortestText(o.perturb) +
                     ": expected a fraction of dx in [0, 0.5)");
  const auto n = static_cast<std::size_t>(scene.cells);
  // As sph::Solver lays them out (tests/particles/test_writers.cpp holds the two to the bit).
  const double dx = 1.0 / scene.cells;
  const std::size_t count = n * n;
  Fields f;
  resizeAll(f, count);
  sph::latticePositions(scene.cells, o.perturb, o.seed, f.x, f.y);
  const analytic::Solution exact(sph::solutionParameters(scene));
  exact.evaluate(0.0, f.x.data(), f.y.data(), count,
                 {f.u.data(), f.v.data(), f.p.data(), f.rho.data(), nullptr});
  const double h = scene.sph.hOverDx / scene.cells;  // the solver's kernel_.h()
  for (std::size_t k = 0; k < count; ++k) {
    f.mass[k] = f.rho[k] * dx * dx;
    f.volume[k] = f.mass[k] / f.rho[k];
    f.h[k] = h;
  }
  return toFrame(std::move(f), scene.scales, o.dimensional,
                 o.perturb > 0.0 ? "perturbed lattice" : "lattice");
}

Frame meshState(const Scene& scene, CellValue value, bool dimensional) {
  scene.validate();
  const auto n = static_cast<std::size_t>(scene.cells);
  const double dx = scene.cellSize();
  std::vector<double> centres(n);
  for (std::size_t i = 0; i < n; ++i) centres[i] = (static_cast<double>(i) + 0.5) * dx;
  const double width = value == CellValue::Average ? dx : 0.0;
  const std::size_t count = n * n;
  Fields f;
  resizeAll(f, count);
  const analytic::Solution exact(scene.solutionParameters());
  exact.evaluateGrid(0.0, centres.data(), n, centres.data(), n, width, width,
                     {f.u.data(), f.v.data(), f.p.data(), f.rho.data(), nullptr});
  for (std::size_t j = 0; j < n; ++j)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = j * n + i;
      f.x[c] = centres[i];
      f.y[c] = centres[j];
      f.volume[c] = dx * dx;
      f.mass[c] = f.rho[c] * f.volume[c];
      f.h[c] = dx;
    }
  return toFrame(std::move(f), scene.scales, dimensional,
                 value == CellValue::Average ? "cell averages" : "cell centres");
}

}  // namespace wctgv::particles
