// volScalarField / volVectorField files of a case's time directory, ascii or binary.
#pragma once

#include <string>
#include <vector>

#include "scene/openfoam.hpp"

namespace wctgv::foam {

struct PatchCondition {
  std::string patch;
  std::string type;  // cyclic, empty, ...
};

struct VolField {
  std::string name;             // object: U, p, T
  std::string dimensions;       // "[0 1 -1 0 0 0 0]"
  int components = 1;           // 1: scalar, 3: vector
  std::vector<double> values;   // components per cell, interleaved; empty when uniform
  std::vector<double> uniform;  // the uniform value (components entries) when values is empty
  std::vector<PatchCondition> boundary;
};

// `timeDir` is the time directory ("CASE/0"); `location` the header's location ("0").
void writeVolField(const std::string& timeDir, const std::string& location, const VolField& field,
                   FoamFormat format);

}  // namespace wctgv::foam
