// Another code run on the scene by the `external` runner (run/external_runner.cpp): how it is
// started, what it is handed and what it writes back. They live in the `external { ... }` block
// of system/wctgvDict; a spec sets them like any other key (external.command, ...), so a study
// runs a user's code beside openfoam, sph and spectral with nothing compiled in.
#pragma once

#include <string>
#include <vector>

#include "scene/field.hpp"

namespace wctgv {

struct ExternalParams {
  // The name its results carry (results.csv's solver column, the report's legends).
  std::string label = "external";
  // A shell command, run in the case directory, with placeholders: {state} the exported initial
  // state, {output} the directory it must write into, {case}, {cells}, {mach}, {reynolds},
  // {endTime}, {writeInterval}, {initialState}, {hOverDx} (dimensionless), {examples} the
  // toolkit's examples/ directory. Empty: no external code (the runner refuses to run).
  std::string command;
  // The initial state handed to it (`wctgv export --format`): csv, vtp or h5part.
  std::string state = "csv";
  // What it writes into {output}: auto (from the files' extensions), csv, vtp, vtu, vtk, pvd,
  // h5part or pysph; read by particles/ as `wctgv errors --particles` reads it.
  std::string format = "auto";
  // Its names for the toolkit's fields, "u=Vel.x,p=Press" (`--fields`); empty: common names.
  std::string fields;
  // Both the state and what it writes are dimensional (the scene's L, U0, rho0, p_ref).
  bool dimensional = false;

  void validate() const;  // InvalidParameter naming the key (external.label, ...)
};

// Every parameter, in wctgvDict's order.
const std::vector<Field<ExternalParams>>& externalFields();

}  // namespace wctgv
