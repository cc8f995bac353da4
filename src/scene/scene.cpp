#include "scene/scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv {
void Scene::validate() const {
  scales.validate();
  if (cells < 4 || cells > 65536)
    throw InvalidParameter("cells",
                           "cells: expected N in [4, 65536], got " + std::to_string(cells));
  if (!(endTime > 0.0 && std::isfinite(endTime)))
    throw InvalidParameter("endTime",
                           "end-time: expected a finite time > 0, got " + shortestText(endTime));
  if (!(writeInterval > 0.0 && writeInterval <= endTime))
    throw InvalidParameter("writeInterval", "write-interval: expected a value in (0, end-time = " +
                                                shortestText(endTime) + "], got " +
                                                shortestText(writeInterval));
  checkRanges(sceneFields(), *this, "");
}

const std::vector<Field<Scene>>& sceneFields() {
  static const std::vector<Field<Scene>> table = {
      field::number<Scene>(
          "length", [](Scene& s) -> double& { return s.scales.length; },
          "L [m], side of the periodic square"),
      field::number<Scene>(
          "velocity", [](Scene& s) -> double& { return s.scales.velocity; },
          "U0 [m/s], peak velocity"),
      field::number<Scene>(
          "density", [](Scene& s) -> double& { return s.scales.density; }, "rho0 [kg/m^3]"),
      field::number<Scene>(
          "pRef", [](Scene& s) -> double& { return s.scales.pRef; },
          "p_ref [Pa], pressure at rho = rho0"),
      field::number<Scene>(
          "mach", [](Scene& s) -> double& { return s.scales.mach; }, "Ma = U0/c0"),
      field::orInfinity(field::number<Scene>(
          "reynolds", [](Scene& s) -> double& { return s.scales.reynolds; },
          "Re = U0 L/nu, inf: inviscid")),
      field::choice(
          "viscousForm", &Scene::viscousForm,
          [](analytic::ViscousForm f) { return analytic::toString(f); },
          [](const std::string& w, const std::string& what) {
            return analytic::parseViscousForm(w.c_str(), what.c_str());
          },
          "D, N or K (docs/solution.md)"),
      field::choice(
          "initialState", &Scene::initialState,
          [](analytic::InitialState i) { return analytic::toString(i); },
          [](const std::string& w, const std::string& what) {
            return analytic::parseInitialState(w.c_str(), what.c_str());
          },
          "wc or classic"),
      field::integer("cells", &Scene::cells, "N: N x N cells"),
      field::foamOnly(field::choice(
          "cellValue", &Scene::cellValue, [](CellValue v) { return toString(v); }, parseCellValue,
          "average or centre")),
      field::foamOnly(field::choice(
          "solver", &Scene::solver, [](FoamSolver v) { return toString(v); }, parseFoamSolver,
          "OpenFOAM solver of the case")),
      field::foamOnly(field::choice(
          "format", &Scene::format, [](FoamFormat v) { return toString(v); }, parseFoamFormat,
          "ascii or binary")),
      field::number("endTime", &Scene::endTime, "dimensionless"),
      field::number("writeInterval", &Scene::writeInterval, "dimensionless"),
      field::foamOnly(
          field::number("courant", &Scene::courant, "acoustic Courant number (c0 + U0) dt/dx",
                        Range::leftOpen(0, 10))),
  };
  return table;
}

const std::vector<SceneBlock>& sceneBlocks() {
  static const std::vector<SceneBlock> blocks = [] {
    SceneBlock sph{"sph",
                   "The delta-SPH solver (`wctgv sph`) on the same scene: `motion` selects the "
                   "scheme, whose preset\n// gives every key not written here (docs/sph.md).",
                   {},
                   [](const Scene& s) { s.sph.validate(); },
                   "motion",
                   [](Scene& s) { s.sph = sphPreset(s.sph.motion); },
                   [](const Scene& s, const std::string& key) {
                     return sphKeyIgnored(key, s.sph.motion);
                   }};
    for (const auto& f : sphFields())
      sph.fields.push_back(field::optional(field::within(&Scene::sph, f)));
    SceneBlock external{
        "external",
        "Another code on the same scene (`wctgv run-case --solver external`); see docs/external.md.",
        {}, [](const Scene& s) { s.external.validate(); }, "", {}, {}};
    for (const auto& f : externalFields())
      external.fields.push_back(field::optional(field::within(&Scene::external, f)));
    return std::vector<SceneBlock>{sph, external};
  }();
  return blocks;
}

const SceneBlock* blockOf(const std::string& key) {
  const auto dot = key.find('.');
  if (dot == std::string::npos) return nullptr;
  for (const auto& b : sceneBlocks())
    if (key.compare(0, dot, b.name) == 0 && dot == b.name.size()) return &b;
  return nullptr;
}

std::pair<const SceneBlock*, const Field<Scene>*> blockField(const std::string& key) {
  const SceneBlock* b = blockOf(key);
  if (!b) return {nullptr, nullptr};
  const auto* f = findField(b->fields, key.substr(b->name.size() + 1));
  return f ? std::pair{b, f} : std::pair<const SceneBlock*, const Field<Scene>*>{nullptr, nullptr};
}

bool physicsKey(const std::string& key) {
  const Field<Scene>* f = findField(sceneFields(), key);
  return f && !f->foamOnly;
}

const Field<Scene>* sceneField(const std::string& key) {
  if (const auto* f = findField(sceneFields(), key)) return f;
  return blockField(key).second;
}

std::string defaultText(const std::string& key) {
  static const Scene defaults;
  if (const auto* f = sceneField(key)) return f->text(defaults);
  throw std::logic_error("defaultText: no parameter '" + key + "'");
}

analytic::Parameters Scene::solutionParameters() const {
  return analytic::Parameters{scales.eps(), scales.nu(), viscousForm, initialState};
}

std::vector<double> Scene::writeTimes() const {
  std::vector<double> times{0.0};
  const long writes = std::lround(endTime / writeInterval);
  for (long k = 1; k <= writes; ++k)
    times.push_back(std::min(endTime, static_cast<double>(k) * writeInterval));
  return times;
}

std::vector<std::string> differingKeys(const Scene& a, const Scene& b) {
  std::vector<std::string> out;
  for (const auto& f : sceneFields())
    if (f.text(a) != f.text(b)) out.push_back(f.key + " (" + f.text(a) + " vs " + f.text(b) + ")");
  for (const auto& block : sceneBlocks())
    for (const auto& f : block.fields)
      if (f.text(a) != f.text(b))
        out.push_back(block.name + "." + f.key + " (" + f.text(a) + " vs " + f.text(b) + ")");
  return out;
}

}  // namespace wctgv
