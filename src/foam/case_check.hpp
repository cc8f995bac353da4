// The case check: before a case is run or measured, what the solver will read is compared with the
// Scene it is measured against, so that a case edited by hand (or a wctgvDict edited without the
// case) cannot give plausible but wrong numbers. What is expected is what `wctgv init` would write
// for the scene (foam/case_writer.hpp), never a second derivation of it:
//   - the mesh: N^2 cells of the uniform lattice on [0, L]^2, each cyclic face facing its partner
//     across the domain;
//   - constant/*: every entry of the solver's template (rho0, p0, psi, mu; rhoPimpleFoam's
//     thermophysical dictionary), numbers to 1e-9 relative;
//   - 0/: the initial fields of the scene's state, to 1e-12 of each field's largest value (only
//     time 0, so a case the solver has run passes as before);
//   - system/controlDict: end and write times, time step, format.
// A contradiction in the first three changes the flow the solver computes and is an InputError
// naming the file, the entry and both values. A different controlDict only changes which times
// are computed and how, not what they should be: a warning.
#pragma once

#include <string>
#include <vector>

#include "foam/case_reader.hpp"
#include "scene/scene.hpp"

namespace wctgv::foam {

struct CheckOptions {
  // Where the scene came from, as messages name it: "CASE/system/wctgvDict", or "the flags".
  std::string sceneSource;
  // False for a scene given by flags: a case that OpenFOAM's own tools initialised and whose
  // times the flags do not give; only the mesh and constant/ are checked.
  bool fromDict = true;
};

// The warnings, one line each (without "warning: "); InputError on the first contradiction.
std::vector<std::string> checkCase(const CaseReader& reader, const Scene& scene,
                                   const CheckOptions& options);

// The scene of a case without system/wctgvDict, from the files the solver reads: cells and L
// from the mesh, the solver from controlDict's application, rho0, p_ref, psi and mu from
// constant/ (U0 and so Mach and Reynolds from the peak of 0/U), times from controlDict, and the
// initial state and cell value as the ones whose 0/ the case holds to 1e-12. InputError naming
// the file when the case is not a WC-TGV of any scene.
Scene sceneFromCaseFiles(const CaseReader& reader);

}  // namespace wctgv::foam
