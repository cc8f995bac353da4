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

#include <optional>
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

// The time directory 0 of the case, where the initial fields are; nullptr when it has none.
const TimeDir* zeroTime(const CaseReader& reader);

// The first value of `zero`'s fields that is not `scene`'s initial state (to 1e-12 of the field's
// largest), as the InputError's message would give it; none when every field is the scene's. The
// check of 0/, and the test that finds the scene of a case from its files (foam/case_scene.hpp).
std::optional<std::string> initialFieldsDiffer(const CaseReader& reader, const TimeDir& zero,
                                               const Scene& scene, const CheckOptions& options);

}  // namespace wctgv::foam
