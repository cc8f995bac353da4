#include "foam/case_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "core/text.hpp"
#include "foam/case_check.hpp"
#include "foam/case_writer.hpp"
#include "foam/dictionary.hpp"

namespace wctgv::foam {
namespace {

double largestAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// A word the parsers reject is the file's fault here, not the user's flag: an InputError.
template <class Parse>
auto fromFile(Parse parse) {
  try {
    return parse();
  } catch (const UsageError& e) {
    throw InputError(e.what());
  }
}

// The steps of sceneFromCaseFiles, each from the files it reads.

// cells and L from the mesh, which must be an N x N lattice.
void fromMesh(const CaseReader& reader, Scene& s) {
  const PolyMesh& mesh = reader.mesh();
  const long side = std::lround(std::sqrt(static_cast<double>(mesh.cells)));
  if (side * side != mesh.cells)
    throw InputError(reader.path() + "/constant/polyMesh: " + std::to_string(mesh.cells) +
                     " cells, not an N x N lattice; without system/wctgvDict the scene is taken "
                     "from the case files (`wctgv init` writes a case with one)");
  s.cells = static_cast<int>(side);
  double length = 0;
  for (std::size_t p = 0; p < mesh.points.size(); p += 3) length = std::max(length, mesh.points[p]);
  s.scales.length = length;
}

// The solver (and so the viscous form) and the format from controlDict.
void fromControl(const Dictionary& control, Scene& s) {
  s.solver = fromFile([&] {
    return parseFoamSolver(control.word("application"), control.file() + ": entry 'application'");
  });
  s.viscousForm = viscousFormOf(s.solver);
  if (const auto* f = control.find("writeFormat"); f && f->value.size() == 1)
    s.format = fromFile([&] {
      return parseFoamFormat(f->value[0].text, control.file() + ": entry 'writeFormat'");
    });
}

// What constant/ gives: the fluid's rho0, p0, psi and mu, where the solver reads them.
struct Fluid {
  double rho0, p0, psi, mu;
};

Fluid fromConstant(const std::string& dir, FoamSolver solver) {
  if (solver == FoamSolver::SonicLiquidFoam) {
    const Dictionary thermo = Dictionary::read(dir + "/constant/thermodynamicProperties");
    return {thermo.scalar("rho0"), thermo.scalar("p0"), thermo.scalar("psi"),
            Dictionary::read(dir + "/constant/transportProperties").scalar("mu")};
  }
  const Dictionary thermo = Dictionary::read(dir + "/constant/thermophysicalProperties");
  const Dictionary& eos = thermo.subDict("mixture").subDict("equationOfState");
  const double rho0 = eos.scalar("rho0"), p0 = eos.scalar("p0");
  // psi: the inverse of case_writer's B = rho0/psi - p0.
  return {rho0, p0, rho0 / (eos.scalar("B") + p0),
          thermo.subDict("mixture").subDict("transport").scalar("mu")};
}

// The scene of one initial state and cell value: U0 (and so Mach and Reynolds) from the peak of
// 0/U, the times from controlDict's, in units of that U0.
Scene withState(Scene c, const Fluid& fluid, double peak, const Dictionary& control,
                analytic::InitialState state, CellValue value) {
  const double dtCase = control.scalar("deltaT"), endCase = control.scalar("endTime"),
               writeCase = control.scalar("writeInterval");
  c.initialState = state;
  c.cellValue = value;
  // The peak of the initial velocity is U0 times that of the dimensionless state, which itself
  // depends on Mach = U0 sqrt(psi) only at O(Ma^2): a few fixed-point steps.
  double u0 = peak;
  for (int k = 0; k < 8; ++k) {
    c.scales.velocity = u0;
    c.scales.mach = u0 * std::sqrt(fluid.psi);
    c.scales.reynolds = fluid.mu > 0 ? fluid.rho0 * u0 * c.scales.length / fluid.mu
                                     : std::numeric_limits<double>::infinity();
    if (!(c.scales.mach > 0 && c.scales.mach < 1)) break;
    u0 *= peak / largestAbs(initialFields(c)[0].values);
  }
  c.endTime = c.scales.fromTime(endCase);
  c.writeInterval = c.scales.fromTime(writeCase);
  // The acoustic limit's Courant number that gives the case's step (the viscous limit and the
  // whole steps per write interval may shorten it: a warning at most); outside the scene's range,
  // the default, and the different step is the check's warning.
  c.courant = c.scales.fromTime(dtCase) * (1.0 / c.scales.mach + 1.0) * c.cells;
  if (const auto* f = findField(sceneFields(), "courant");
      f->range && !f->range->contains(c.courant))
    c.courant = Scene{}.courant;
  return c;
}

}  // namespace

Scene sceneFromCaseFiles(const CaseReader& reader) {
  const std::string dir = reader.path();
  Scene s;
  fromMesh(reader, s);
  const Dictionary control = Dictionary::read(dir + "/system/controlDict");
  fromControl(control, s);
  const Fluid fluid = fromConstant(dir, s.solver);
  s.scales.density = fluid.rho0;
  s.scales.pRef = fluid.p0;

  const TimeDir* zero = zeroTime(reader);
  if (!zero)
    throw IoError(dir +
                  "/0: no initial fields, from which a case without system/wctgvDict "
                  "takes U0 (`wctgv init` writes a case with both)");
  const double peak = largestAbs(reader.field(*zero, "U").values);
  if (!(peak > 0) || !(fluid.psi > 0) || !(fluid.rho0 > 0) || !(fluid.mu >= 0))
    throw InputError(dir + ": no WC-TGV scene has these files (peak |U| " + shortestText(peak) +
                     ", psi " + shortestText(fluid.psi) + ", rho0 " + shortestText(fluid.rho0) +
                     ", mu " + shortestText(fluid.mu) + ")");

  // The initial state and cell value: the first whose 0/ the case holds.
  const CheckOptions options{"the case files", true};
  std::string tried;
  for (const auto state :
       {analytic::InitialState::WeaklyCompressible, analytic::InitialState::Classic})
    for (const CellValue value : {CellValue::Average, CellValue::Centre}) {
      const Scene c = withState(s, fluid, peak, control, state, value);
      tried += std::string(tried.empty() ? "" : ", ") + analytic::toString(state) + " " +
               toString(value);
      try {
        c.validate();
      } catch (const UsageError& e) {
        throw InputError(dir + ": the scene the case files give is not valid: " + e.what() +
                         " (`wctgv init` writes a case with system/wctgvDict)");
      }
      if (!initialFieldsDiffer(reader, *zero, c, options)) return c;
    }
  throw InputError(dir +
                   "/0/U: the initial fields are not those of a WC-TGV scene with the "
                   "mesh and constant/ of this case (tried " +
                   tried +
                   "); without system/wctgvDict the scene is taken from the case files (`wctgv "
                   "init` writes a case with one)");
}

}  // namespace wctgv::foam
