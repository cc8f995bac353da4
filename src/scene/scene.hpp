// The Scene: every physical and numerical parameter of one run. `wctgv init` writes it into the
// case as system/wctgvDict and every later step reads it back from there, so all steps of a case
// see the same parameters; the defaults here are the only ones (sceneFields() lists the keys).
// Times are dimensionless (units of L/U0).
#pragma once

#include <string>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "scene/external_params.hpp"
#include "scene/field.hpp"
#include "scene/openfoam.hpp"
#include "scene/scales.hpp"
#include "scene/sph_params.hpp"

namespace wctgv {

struct Scene {
  Scales scales;  // L, U0, rho0, p_ref, Mach, Reynolds
  analytic::ViscousForm viscousForm = analytic::ViscousForm::D;
  analytic::InitialState initialState = analytic::InitialState::WeaklyCompressible;

  int cells = 64;                            // N: the mesh is N x N cells, the SPH lattice N x N
  CellValue cellValue = CellValue::Average;  // exact cell averages (see foam/case_writer.hpp)
  FoamSolver solver = FoamSolver::SonicLiquidFoam;
  FoamFormat format = FoamFormat::Ascii;
  double endTime = 1.0;        // dimensionless end time
  double writeInterval = 0.1;  // dimensionless time between written times
  // Acoustic Courant number (c0 + U0) dt / dx. 0.2 keeps the time error of backward (BDF2) in
  // sonicLiquidFoam below the spatial error being measured (docs/usage.md, `wctgv init`).
  double courant = 0.2;

  SphParams sph;  // the particle solver's numerics, same scene
  ExternalParams external;  // another code run on it (the `external` runner)

  // UsageError naming the first parameter out of range. Mach above 0.3 is valid but warned of by
  // the CLI (the expansion in Ma^2 loses accuracy there).
  void validate() const;

  analytic::Parameters solutionParameters() const;
  double cellSize() const { return 1.0 / cells; }  // dimensionless

  // 0 and every write interval up to endTime (the last one shortened to end there), dimensionless.
  std::vector<double> writeTimes() const;
};

// The top-level parameters, in wctgvDict's order (the blocks' are sceneBlocks()).
const std::vector<Field<Scene>>& sceneFields();

// A block of wctgvDict ("sph { ... }", "external { ... }"): its fields seen from the Scene, so
// wctgvDict, a spec's keys (<block>.<key>) and the results' columns treat every block alike.
struct SceneBlock {
  std::string name;
  std::string comment;  // written above it in wctgvDict
  std::vector<Field<Scene>> fields;  // keys without the block's prefix
  std::function<void(const Scene&)> validate;  // InvalidParameter naming the key inside it
  // A block whose other keys default by one of its keys (sph's motion selects a scheme): that key,
  // read first; `preset` resets the block to the defaults its value selects, and `ignored` says
  // why a key means nothing under it ("" when it does). Empty for a block of plain defaults.
  std::string presetKey;
  std::function<void(Scene&)> preset;
  std::function<std::string(const Scene&, const std::string& key)> ignored;
};
const std::vector<SceneBlock>& sceneBlocks();
// The block a key "sph.delta" is in, by its prefix (nullptr for a top-level key or no such block).
const SceneBlock* blockOf(const std::string& key);
// The block of a key "sph.delta" and its field; {nullptr, nullptr} for a top-level key or an
// unknown block or key.
std::pair<const SceneBlock*, const Field<Scene>*> blockField(const std::string& key);
// Whether a top-level key is read by the physics alone (not foamOnly): what every solver that
// is not OpenFOAM reads of the top level.
bool physicsKey(const std::string& key);
// Any parameter by its key, a top-level one or <block>.<key>; nullptr when there is none.
const Field<Scene>* sceneField(const std::string& key);
// The keys whose values differ between two scenes (sph.<key> for the SPH ones), each as
// "key (A vs B)" with the values as wctgvDict writes them, in wctgvDict's order.
std::vector<std::string> differingKeys(const Scene& a, const Scene& b);
// A parameter's default as wctgvDict writes it: "100" for reynolds. `key` is a top-level key or
// sph.<key>.
std::string defaultText(const std::string& key);

}  // namespace wctgv
