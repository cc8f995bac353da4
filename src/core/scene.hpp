// The Scene: every physical and numerical parameter of one run. It is the single source of truth:
// `wctgv init` writes it into the case as system/wctgvDict and every later step reads it back
// from there, so no parameter is derived twice. Times are dimensionless (units of L/U0).
#pragma once

#include <string>

#include "analytic/scaling.hpp"
#include "analytic/wctgv_solution.hpp"
#include "sph/params.hpp"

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

// The viscous term each OpenFOAM solver discretises (shared/wctgv-solution.md): sonicLiquidFoam
// has laplacian(mu, U), form D; rhoPimpleFoam laminar the full Stokes stress, form N.
analytic::ViscousForm viscousFormOf(FoamSolver solver);

struct Scene {
  analytic::Scales scales;  // L, U0, rho0, p_ref, Mach, Reynolds
  analytic::ViscousForm viscousForm = analytic::ViscousForm::D;
  analytic::InitialState initialState = analytic::InitialState::WeaklyCompressible;

  int cells = 64;                            // N: the mesh is N x N cells, the SPH lattice N x N
  CellValue cellValue = CellValue::Average;  // exact cell averages (see foam/case_writer.hpp)
  FoamSolver solver = FoamSolver::SonicLiquidFoam;
  FoamFormat format = FoamFormat::Ascii;
  double endTime = 1.0;        // dimensionless end time
  double writeInterval = 0.1;  // dimensionless time between written times
  // Acoustic Courant number (c0 + U0) dt / dx. 0.2: at 0.5 the time error of backward (BDF2) in
  // sonicLiquidFoam reaches 7e-5 in U on 64^2, the size of the spatial error being measured.
  double courant = 0.2;

  SphParams sph;  // the particle solver's numerics, same scene

  // UsageError naming the first parameter out of range. Mach above 0.3 is valid but warned of by
  // the CLI (the expansion in Ma^2 loses accuracy there).
  void validate() const;

  analytic::Parameters solutionParameters() const;
  // The dimensionless time step: the acoustic limit courant dx / (c0 + U0) and the viscous limit
  // dx^2 / (4 nu), shortened so that a whole number of steps fills each write interval.
  double timeStep() const;
  double cellSize() const { return 1.0 / cells; }  // dimensionless
};

}  // namespace wctgv
