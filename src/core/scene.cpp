#include "core/scene.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv {
const char* toString(FoamSolver solver) {
  return solver == FoamSolver::RhoPimpleFoam ? "rhoPimpleFoam" : "sonicLiquidFoam";
}
const char* toString(FoamFormat format) {
  return format == FoamFormat::Binary ? "binary" : "ascii";
}
const char* toString(CellValue value) {
  return value == CellValue::Centre ? "centre" : "average";
}

FoamSolver parseFoamSolver(const std::string& text, const std::string& what) {
  if (text == "sonicLiquidFoam") return FoamSolver::SonicLiquidFoam;
  if (text == "rhoPimpleFoam") return FoamSolver::RhoPimpleFoam;
  throw UsageError(what + ": expected sonicLiquidFoam or rhoPimpleFoam, got '" + text + "'");
}
FoamFormat parseFoamFormat(const std::string& text, const std::string& what) {
  if (text == "ascii") return FoamFormat::Ascii;
  if (text == "binary") return FoamFormat::Binary;
  throw UsageError(what + ": expected ascii or binary, got '" + text + "'");
}
CellValue parseCellValue(const std::string& text, const std::string& what) {
  if (text == "average") return CellValue::Average;
  if (text == "centre") return CellValue::Centre;
  throw UsageError(what + ": expected average or centre, got '" + text + "'");
}

analytic::ViscousForm viscousFormOf(FoamSolver solver) {
  return solver == FoamSolver::RhoPimpleFoam ? analytic::ViscousForm::N : analytic::ViscousForm::D;
}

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
  if (!(courant > 0.0 && courant <= 10.0))
    throw InvalidParameter("courant",
                           "courant: expected a value in (0, 10], got " + shortestText(courant));
}

analytic::Parameters Scene::solutionParameters() const {
  return analytic::Parameters{scales.eps(), scales.nu(), viscousForm, initialState};
}

double Scene::timeStep() const {
  const double dx = cellSize();
  double dt = courant * dx / (1.0 / scales.mach + 1.0);
  if (!scales.isInviscid()) dt = std::min(dt, 0.25 * dx * dx / scales.nu());
  const double steps = std::ceil(writeInterval / dt - 1e-9);
  return writeInterval / steps;
}

}  // namespace wctgv
