#include "scene/openfoam.hpp"

#include "core/error.hpp"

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

}  // namespace wctgv
