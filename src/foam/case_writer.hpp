// A complete OpenFOAM case of the WC-TGV from a Scene: the template of foamCase/<solver>/ with
// the scene's values substituted, the periodic mesh in constant/polyMesh, the initial fields in
// 0/, the scene itself in system/wctgvDict, the centre-pressure function objects appended to
// system/controlDict (foam/centre_probes.hpp), and the empty CASE.foam that ParaView opens. The
// case is built in a temporary sibling directory and renamed into place, so a failure leaves
// nothing behind and a user's case is never half replaced.
//
// Cell values. A finite-volume solver's unknowns are cell averages, so by default each cell gets
// the exact average of the analytic field over it (every term of the solution is a product of
// sines and cosines, whose averages are closed-form: analytic::Harmonics). Sampling at the centre
// (cellValue centre) differs from it by O(dx^2) and is kept for comparison.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "foam/field_writer.hpp"
#include "scene/scene.hpp"

namespace wctgv::foam {

// The directory of the template cases: $WCTGV_FOAMCASE_DIR, else the source tree's foamCase/.
std::string templateRoot();

// The @NAME@ values that the templates of foamCase/ use, all dimensional.
std::map<std::string, std::string> templateValues(const Scene& scene);

// A template file's text with every @NAME@ replaced from `values`; InputError naming `file` and
// the line for a placeholder without a value.
std::string instantiateText(const std::string& text, const std::string& file,
                            const std::map<std::string, std::string>& values);

// Copies `templateDir` into `caseDir`, replacing every @NAME@ from `values`; InputError naming the
// template file and line for a placeholder without a value.
void instantiateTemplate(const std::string& templateDir, const std::string& caseDir,
                         const std::map<std::string, std::string>& values);

// The fields of 0/ (U, p, and T for rhoPimpleFoam), dimensional, as writeCase writes them: the
// case check compares a case's 0/ with these.
std::vector<VolField> initialFields(const Scene& scene);

// "CASE.foam" for the case directory CASE: the empty file `writeCase` puts in the case for
// ParaView's OpenFOAM reader (File > Open CASE/CASE.foam).
std::string foamFileName(const std::string& casePath);

// The case's time step (controlDict's deltaT), dimensionless: the acoustic limit courant dx /
// (c0 + U0) and the viscous limit dx^2 / (4 nu), shortened so that a whole number of steps fills
// each write interval.
double timeStep(const Scene& scene);
// The steps of timeStep() to endTime: what the OpenFOAM run will take.
long plannedSteps(const Scene& scene);

// controlDict's timePrecision (timeFormat general): 10 significant digits, or more where the
// log's "Time =" lines (what a study's progress and a failed run's time are read from) need them
// to tell one step from the next, and where two written times would share a name. Not more: the
// written times are then named as the write times themselves (0.5, 6) and not as the sum of
// deltaT OpenFOAM accumulates (5.99999999999894, which 12 digits named 5.999999999999: OpenFOAM
// adds digits to a write time's name while it is more than 10^-timePrecision from the sum). The
// function objects' files give each step's time at these digits, which sameTime (1e-9) matches
// with the probes' 17. Past ~5e5 steps the sum's round-off outgrows 10^-10 and names show it.
int timePrecision(const Scene& scene);
// The names the solver gives the written times with `precision`, from OpenFOAM's own arithmetic
// (Time::operator++ of v1912: the time the sum of deltaT, a write where the step count passes a
// multiple of writeInterval, the precision raised until the name is within min(10^-precision,
// deltaT/10) of the sum), with controlDict's numbers as it reads them. "0" first.
std::vector<std::string> writtenTimeNames(const Scene& scene, int precision);

// Above this many time steps a case is refused unless asked for (`--allow-long`): 1e6 steps of a
// 64^2 case are hours, and a slip such as reynolds 0.001 plans millions.
constexpr long kMaxSteps = 1000000;

// UsageError "the case would take N time steps (...), more than 1e6; ... or pass --allow-long"
// when the scene plans more than kMaxSteps and `allowLong` is false.
void requireFewSteps(const Scene& scene, bool allowLong);

// Writes the whole case (see above), refused by requireFewSteps unless `allowLong`. IoError when
// `casePath` exists and is not empty and `force` is false, or cannot be written.
void writeCase(const std::string& casePath, const Scene& scene, bool force,
               bool allowLong = false);

}  // namespace wctgv::foam
