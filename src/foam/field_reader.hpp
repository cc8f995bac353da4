// Reads volScalarField / volVectorField files as OpenFOAM writes them: ascii or binary (the
// header's arch gives label and scalar sizes), gzip-compressed ascii (`name.gz`), `uniform` or
// `nonuniform List<scalar|vector>` (also the `N{value}` form), comments anywhere, any entry
// order, and boundaryField blocks whatever their patches carry (processor patches' binary value
// lists are skipped by their byte count).
#pragma once

#include <string>
#include <vector>

namespace wctgv::foam {

struct FieldFile {
  std::string file;       // the file actually read (name or name.gz)
  std::string foamClass;  // volScalarField, volVectorField
  int components = 1;
  bool uniform = false;
  std::vector<double> values;  // components per cell (the uniform value alone when uniform)
  std::size_t size() const {
    return uniform ? 0 : values.size() / static_cast<std::size_t>(components);
  }
};

// InputError "FILE:LINE: ..." for a malformed or truncated file; IoError when it cannot be read.
FieldFile readField(const std::string& path);
FieldFile parseField(std::string text, const std::string& file);

}  // namespace wctgv::foam
