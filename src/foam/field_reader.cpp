#include "foam/field_reader.hpp"

#include "core/error.hpp"
#include "foam/foam_file.hpp"

namespace wctgv::foam {
namespace {

FieldFile parse(FoamFile f) {
  FieldFile out;
  out.file = f.path();
  out.foamClass = f.foamClass();
  if (out.foamClass == "volScalarField")
    out.components = 1;
  else if (out.foamClass == "volVectorField")
    out.components = 3;
  else
    throw InputError(where(f.header(), f.header().require("class")) +
                     "expected volScalarField or volVectorField, got '" + out.foamClass + "'");
  Tokenizer& tokens = f.tokens();
  bool found = false;
  Token t;
  while (tokens.next(t)) {
    if (t.kind == Token::Kind::Punct && t.text == ";") continue;
    if (t.text != "internalField") {
      f.skipValue(t.text, t.line);
      continue;
    }
    found = true;
    Token kind;
    if (!tokens.next(kind)) throw f.error("internalField: truncated");
    if (kind.text == "uniform") {
      out.uniform = true;
      Token v;
      for (int c = 0; c < out.components; ++c) {
        if (!tokens.next(v)) throw f.error("internalField: truncated");
        if (out.components > 1 && c == 0) {
          if (v.text != "(")
            throw InputError(f.path(), v.line,
                             "internalField: expected '(' of a vector, got '" + v.text + "'");
          tokens.next(v);
        }
        if (v.kind != Token::Kind::Number)
          throw InputError(f.path(), v.line,
                           "internalField: expected a number, got '" + v.text + "'");
        out.values.push_back(v.number);
      }
      if (out.components > 1 && (!tokens.next(v) || v.text != ")"))
        throw f.error("internalField: expected ')' closing the vector");
    } else if (kind.text == "nonuniform") {
      Token type;
      tokens.next(type);
      const std::string expected = out.components == 1 ? "List<scalar>" : "List<vector>";
      if (type.text != expected)
        throw InputError(f.path(), type.line,
                         "internalField: expected " + expected + ", got '" + type.text + "'");
      out.values = f.readScalars(out.components, "internalField");
    } else {
      throw InputError(f.path(), kind.line,
                       "internalField: expected uniform or nonuniform, got '" + kind.text + "'");
    }
    Token semi;
    if (!tokens.next(semi) || semi.text != ";")
      throw f.error("internalField: expected ';' after the value");
  }
  if (!found) throw f.error("missing entry 'internalField'");
  return out;
}

}  // namespace

FieldFile parseField(std::string text, const std::string& file) {
  return parse(FoamFile::fromText(std::move(text), file));
}

FieldFile readField(const std::string& path) {
  return parse(FoamFile::open(path));
}

}  // namespace wctgv::foam
