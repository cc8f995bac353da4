// Reads volScalarField / volVectorField files as OpenFOAM writes them: ascii or binary (the
// header's arch gives label and scalar sizes), `uniform` or `nonuniform List<scalar|vector>`,
// comments anywhere, any entry order. The internal field's list is parsed straight from the text
// (std::from_chars) or copied from the raw bytes.
#pragma once

#include <string>
#include <vector>

#include "foam/dictionary.hpp"

namespace wctgv::foam {

struct FieldFile {
  std::string file;
  std::string foamClass;  // volScalarField, volVectorField
  int components = 1;
  bool uniform = false;
  std::vector<double> values;  // components per cell (the uniform value alone when uniform)
  std::size_t size() const { return uniform ? 0 : values.size() / components; }
};

// InputError "FILE:LINE: ..." for a malformed or truncated file; IoError when it cannot be read.
FieldFile readField(const std::string& path);
FieldFile parseField(std::string_view text, const std::string& file);

}  // namespace wctgv::foam
