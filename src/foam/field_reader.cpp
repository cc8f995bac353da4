#include "foam/field_reader.hpp"

#include <charconv>
#include <cstring>

#include "core/error.hpp"
#include "core/fs.hpp"

namespace wctgv::foam {
namespace {

struct Arch {
  int labelBytes = 4;
  int scalarBytes = 8;
};

Arch parseArch(const Dictionary& header) {
  Arch a;
  const auto* e = header.find("arch");
  if (!e || e->value.empty()) return a;
  const std::string& s = e->value[0].text;
  if (s.rfind("LSB", 0) != 0)
    throw InputError(where(header, *e) + "expected a little-endian (LSB) arch, got \"" + s + "\"");
  auto size = [&](const char* key, int& out) {
    const auto at = s.find(key);
    if (at == std::string::npos) return;
    out = std::atoi(s.c_str() + at + std::strlen(key)) / 8;
  };
  size("label=", a.labelBytes);
  size("scalar=", a.scalarBytes);
  if ((a.labelBytes != 4 && a.labelBytes != 8) || (a.scalarBytes != 4 && a.scalarBytes != 8))
    throw InputError(where(header, *e) + "expected label=32|64 and scalar=32|64, got \"" + s +
                     "\"");
  return a;
}

void skipSpace(std::string_view t, std::size_t& p, long& line) {
  while (p < t.size()) {
    const char c = t[p];
    if (c == '\n') {
      ++line;
      ++p;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++p;
    } else if (c == '/' && p + 1 < t.size() && t[p + 1] == '/') {
      while (p < t.size() && t[p] != '\n') ++p;
    } else {
      return;
    }
  }
}

void expectChar(std::string_view t, std::size_t& p, long& line, char c, const std::string& file,
                const char* context) {
  skipSpace(t, p, line);
  if (p >= t.size())
    throw InputError(file, line,
                     std::string(context) + ": expected '" + c + "', got end of file (truncated?)");
  if (t[p] != c)
    throw InputError(file, line,
                     std::string(context) + ": expected '" + c + "', got '" + t[p] + "'");
  ++p;
}

double readNumber(std::string_view t, std::size_t& p, long& line, const std::string& file,
                  std::size_t index) {
  skipSpace(t, p, line);
  double v = 0.0;
  const char* first = t.data() + p;
  if (p < t.size() && *first == '+') ++first;
  const auto r = std::from_chars(first, t.data() + t.size(), v);
  if (r.ec != std::errc() || p >= t.size()) {
    std::string got =
        p >= t.size() ? "end of file (truncated?)" : "'" + std::string(t.substr(p, 12)) + "'";
    throw InputError(
        file, line,
        "internalField: expected a number for element " + std::to_string(index) + ", got " + got);
  }
  p = static_cast<std::size_t>(r.ptr - t.data());
  return v;
}

void readList(std::string_view t, Tokenizer& tokens, FieldFile& f, bool binary, const Arch& arch,
              long count) {
  std::size_t p = tokens.offset();
  long line = tokens.line();
  const std::size_t n = static_cast<std::size_t>(count) * static_cast<std::size_t>(f.components);
  f.values.resize(n);
  expectChar(t, p, line, '(', f.file, "internalField");
  if (binary) {
    const std::size_t bytes = n * static_cast<std::size_t>(arch.scalarBytes);
    if (t.size() - p < bytes + 1)
      throw InputError(
          f.file, line,
          "internalField: binary list of " + std::to_string(count) + " elements is truncated");
    if (arch.scalarBytes == 8) {
      std::memcpy(f.values.data(), t.data() + p, bytes);
    } else {
      for (std::size_t i = 0; i < n; ++i) {
        float x;
        std::memcpy(&x, t.data() + p + 4 * i, 4);
        f.values[i] = x;
      }
    }
    p += bytes;
  } else {
    for (std::size_t i = 0; i < static_cast<std::size_t>(count); ++i) {
      if (f.components == 1) {
        f.values[i] = readNumber(t, p, line, f.file, i);
      } else {
        expectChar(t, p, line, '(', f.file, "internalField element");
        for (int c = 0; c < f.components; ++c)
          f.values[i * f.components + c] = readNumber(t, p, line, f.file, i);
        expectChar(t, p, line, ')', f.file, "internalField element");
      }
    }
  }
  expectChar(t, p, line, ')', f.file, "internalField list");
  tokens.seek(p, line);
}

}  // namespace

FieldFile parseField(std::string_view text, const std::string& file) {
  FieldFile f;
  f.file = file;
  Tokenizer tokens(text, file);
  Token t;
  if (!tokens.next(t) || t.text != "FoamFile")
    throw InputError(file, t.line, "expected a FoamFile header");
  if (!tokens.next(t) || t.text != "{")
    throw InputError(file, t.line, "expected '{' after FoamFile");
  const Dictionary header = Dictionary::parseEntries(tokens, false, t.line);
  const std::string format = header.word("format");
  if (format != "ascii" && format != "binary")
    throw InputError(where(header, header.require("format")) + "expected ascii or binary, got '" +
                     format + "'");
  const bool binary = format == "binary";
  const Arch arch = parseArch(header);
  f.foamClass = header.word("class");
  if (f.foamClass == "volScalarField")
    f.components = 1;
  else if (f.foamClass == "volVectorField")
    f.components = 3;
  else
    throw InputError(where(header, header.require("class")) +
                     "expected volScalarField or volVectorField, got '" + f.foamClass + "'");

  bool found = false;
  while (tokens.next(t)) {
    if (t.kind == Token::Kind::Punct && t.text == ";") continue;
    const std::string key = t.text;
    const long keyLine = t.line;
    if (key != "internalField") {
      // Any other entry: skip a { } block or the tokens up to ';'.
      Token v;
      if (!tokens.next(v)) throw InputError(file, keyLine, "entry '" + key + "': truncated");
      if (v.text == "{") {
        Dictionary::parseEntries(tokens, false, v.line);
        continue;
      }
      int depth = 0;
      while (!(v.text == ";" && depth == 0 && v.kind == Token::Kind::Punct)) {
        if (v.kind == Token::Kind::Punct && (v.text == "(" || v.text == "[")) ++depth;
        if (v.kind == Token::Kind::Punct && (v.text == ")" || v.text == "]")) --depth;
        if (!tokens.next(v)) throw InputError(file, keyLine, "entry '" + key + "': expected ';'");
      }
      continue;
    }
    found = true;
    Token kind;
    if (!tokens.next(kind)) throw InputError(file, keyLine, "internalField: truncated");
    if (kind.text == "uniform") {
      f.uniform = true;
      Token v;
      tokens.next(v);
      if (f.components == 1) {
        if (v.kind != Token::Kind::Number)
          throw InputError(file, v.line, "internalField: expected a number, got '" + v.text + "'");
        f.values = {v.number};
      } else {
        if (v.text != "(")
          throw InputError(file, v.line, "internalField: expected '(' of a vector");
        for (int c = 0; c < 3; ++c) {
          tokens.next(v);
          if (v.kind != Token::Kind::Number)
            throw InputError(file, v.line,
                             "internalField: expected a number, got '" + v.text + "'");
          f.values.push_back(v.number);
        }
        tokens.next(v);
        if (v.text != ")") throw InputError(file, v.line, "internalField: expected ')'");
      }
    } else if (kind.text == "nonuniform") {
      Token type, count;
      tokens.next(type);
      const std::string expected = f.components == 1 ? "List<scalar>" : "List<vector>";
      if (type.text != expected)
        throw InputError(file, type.line,
                         "internalField: expected " + expected + ", got '" + type.text + "'");
      if (!tokens.next(count) || count.kind != Token::Kind::Number || count.number < 0 ||
          count.number != static_cast<double>(static_cast<long>(count.number)))
        throw InputError(file, count.line,
                         "internalField: expected the list size, got '" + count.text + "'");
      // The tokenizer stops before a '(' glued to the size ("256(" in binary files).
      readList(text, tokens, f, binary, arch, static_cast<long>(count.number));
    } else {
      throw InputError(file, kind.line,
                       "internalField: expected uniform or nonuniform, got '" + kind.text + "'");
    }
    Token semi;
    if (!tokens.next(semi) || semi.text != ";")
      throw InputError(file, kind.line, "internalField: expected ';' after the value");
  }
  if (!found) throw InputError(file, tokens.line(), "missing entry 'internalField'");
  return f;
}

FieldFile readField(const std::string& path) {
  return parseField(readFile(path), path);
}

}  // namespace wctgv::foam
