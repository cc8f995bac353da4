// What a scene says about its OpenFOAM case: which solver, how files are written, how cells are
// initialised. Apart from the Scene so that the file writers (foam/) need only these choices.
#pragma once

#include <string>

#include "analytic/wctgv_solution.hpp"

namespace wctgv {

enum class FoamSolver { SonicLiquidFoam, RhoPimpleFoam };
enum class FoamFormat { Ascii, Binary };
// How a cell's initial value is taken from the analytic solution.
enum class CellValue { Average, Centre };

const char* toString(FoamSolver solver);
const char* toString(FoamFormat format);
const char* toString(CellValue value);
// UsageError naming `what` and the valid choices.
FoamSolver parseFoamSolver(const std::string& text, const std::string& what);
FoamFormat parseFoamFormat(const std::string& text, const std::string& what);
CellValue parseCellValue(const std::string& text, const std::string& what);

// The viscous term each OpenFOAM solver discretises (docs/solution.md): sonicLiquidFoam
// has laplacian(mu, U), form D; rhoPimpleFoam laminar the full Stokes stress, form N.
analytic::ViscousForm viscousFormOf(FoamSolver solver);

}  // namespace wctgv
