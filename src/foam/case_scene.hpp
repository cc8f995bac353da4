// The scene of a case without system/wctgvDict (a case OpenFOAM's own tools set up, or one from
// elsewhere), from the files the solver reads, so that it can be measured all the same.
#pragma once

#include "foam/case_reader.hpp"
#include "scene/scene.hpp"

namespace wctgv::foam {

// Cells and L from the mesh, the solver from controlDict's application, rho0, p_ref, psi and mu
// from constant/ (U0 and so Mach and Reynolds from the peak of 0/U), times from controlDict, and
// the initial state and cell value as the ones whose 0/ the case holds to 1e-12 (the case
// check's own test, foam/case_check.hpp). InputError naming the file when the case is not a
// WC-TGV of any scene.
Scene sceneFromCaseFiles(const CaseReader& reader);

}  // namespace wctgv::foam
