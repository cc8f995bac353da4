#include "foam/field_writer.hpp"

#include "core/error.hpp"
#include "foam/format.hpp"
#include "foam/output_file.hpp"

namespace wctgv::foam {

void writeVolField(const std::string& timeDir, const std::string& location, const VolField& field,
                   FoamFormat format) {
  const bool binary = format == FoamFormat::Binary;
  const bool vector = field.components == 3;
  WCTGV_ASSERT(field.components == 1 || field.components == 3, "scalar or vector fields only");
  OutputFile f(timeDir + "/" + field.name);
  f.text(header(vector ? "volVectorField" : "volScalarField", location, field.name,
                binary ? "binary" : "ascii"));
  f.text("dimensions      " + field.dimensions + ";\n\n");
  auto value = [&f, vector](const double* v) {
    if (!vector) {
      f.number(v[0]);
      return;
    }
    f.put('(');
    f.number(v[0]);
    f.put(' ');
    f.number(v[1]);
    f.put(' ');
    f.number(v[2]);
    f.put(')');
  };
  if (field.values.empty()) {
    f.text("internalField   uniform ");
    value(field.uniform.data());
    f.text(";\n\n");
  } else {
    const std::size_t n = field.values.size() / static_cast<std::size_t>(field.components);
    f.text(vector ? "internalField   nonuniform List<vector> \n"
                  : "internalField   nonuniform List<scalar> \n");
    f.label(static_cast<std::int64_t>(n));
    f.text("\n(");
    if (binary) {
      f.raw(field.values.data(), field.values.size() * sizeof(double));
    } else {
      f.put('\n');
      for (std::size_t c = 0; c < n; ++c) {
        value(&field.values[c * static_cast<std::size_t>(field.components)]);
        f.put('\n');
      }
    }
    f.text(")\n;\n\n");
  }
  f.text("boundaryField\n{\n");
  for (const auto& b : field.boundary)
    f.text("    " + b.patch + "\n    {\n        type            " + b.type + ";\n    }\n");
  f.text("}\n");
  f.close();
}

}  // namespace wctgv::foam
