#include "foam/foam_file.hpp"

#include <zlib.h>

#include <charconv>
#include <cstring>
#include <filesystem>

#include "core/fs.hpp"

namespace wctgv::foam {
namespace {

std::string gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw IoError(path + ": cannot open");
  std::string out;
  char buffer[1 << 16];
  for (;;) {
    const int n = gzread(f, buffer, sizeof buffer);
    if (n < 0) {
      gzclose(f);
      throw InputError(path + ": corrupt gzip data");
    }
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
  }
  gzclose(f);
  return out;
}

Arch parseArch(const Dictionary& header) {
  Arch a;
  const auto* e = header.find("arch");
  if (!e || e->value.empty()) return a;
  const std::string& s = e->value[0].text;
  if (s.rfind("LSB", 0) != 0)
    throw InputError(where(header, *e) + "expected a little-endian (LSB) arch, got \"" + s + "\"");
  auto size = [&](const char* key, int& out) {
    const auto at = s.find(key);
    if (at != std::string::npos) out = std::atoi(s.c_str() + at + std::strlen(key)) / 8;
  };
  size("label=", a.labelBytes);
  size("scalar=", a.scalarBytes);
  if ((a.labelBytes != 4 && a.labelBytes != 8) || (a.scalarBytes != 4 && a.scalarBytes != 8))
    throw InputError(where(header, *e) + "expected label=32|64 and scalar=32|64, got \"" + s +
                     "\"");
  return a;
}

}  // namespace

int componentsOf(const std::string& type) {
  if (type == "scalar" || type == "label" || type == "sphericalTensor") return 1;
  if (type == "vector") return 3;
  if (type == "symmTensor") return 6;
  if (type == "tensor") return 9;
  return 0;
}

FoamFile FoamFile::open(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && std::filesystem::exists(path + ".gz", ec))
    return FoamFile(gunzip(path + ".gz"), path + ".gz");
  if (!std::filesystem::exists(path, ec)) throw IoError(path + ": no such file");
  return FoamFile(readFile(path), path);
}

FoamFile FoamFile::fromText(std::string text, const std::string& path) {
  return FoamFile(std::move(text), path);
}

FoamFile::FoamFile(std::string text, std::string path)
    : text_(std::make_shared<const std::string>(std::move(text))),
      t_(*text_),
      path_(std::move(path)),
      tokens_(t_, path_) {
  Token t;
  if (!tokens_.next(t) || t.text != "FoamFile")
    throw InputError(path_, t.line, "expected a FoamFile header");
  if (!tokens_.next(t) || t.text != "{")
    throw InputError(path_, t.line, "expected '{' after FoamFile");
  header_ = Dictionary::parseEntries(tokens_, false, t.line);
  const std::string format = header_.word("format");
  if (format != "ascii" && format != "binary")
    throw InputError(where(header_, header_.require("format")) + "expected ascii or binary, got '" +
                     format + "'");
  binary_ = format == "binary";
  arch_ = parseArch(header_);
  class_ = header_.word("class");
}

InputError FoamFile::error(const std::string& message) const {
  return InputError(path_, tokens_.line(), message);
}

void FoamFile::skipSpace() {
  std::size_t p = tokens_.offset();
  long line = tokens_.line();
  while (p < t_.size()) {
    const char c = t_[p];
    if (c == '\n') {
      ++line;
      ++p;
    } else if (c == ' ' || c == '\t' || c == '\r') {
      ++p;
    } else if (c == '/' && p + 1 < t_.size() && t_[p + 1] == '/') {
      while (p < t_.size() && t_[p] != '\n') ++p;
    } else {
      break;
    }
  }
  tokens_.seek(p, line);
}

void FoamFile::expect(char c, const std::string& what) {
  skipSpace();
  const std::size_t p = tokens_.offset();
  if (p >= t_.size())
    throw error(what + ": expected '" + std::string(1, c) + "', got end of file (truncated?)");
  if (t_[p] != c)
    throw error(what + ": expected '" + std::string(1, c) + "', got '" + std::string(1, t_[p]) +
                "'");
  tokens_.seek(p + 1, tokens_.line());
}

double FoamFile::number(const std::string& what, std::size_t index) {
  skipSpace();
  std::size_t p = tokens_.offset();
  double v = 0.0;
  const char* first = t_.data() + p;
  const char* last = t_.data() + t_.size();
  if (first < last && *first == '+') ++first;
  const auto r = std::from_chars(first, last, v);
  if (p >= t_.size() || r.ec != std::errc()) {
    const std::string got =
        p >= t_.size() ? "end of file (truncated?)" : "'" + std::string(t_.substr(p, 12)) + "'";
    throw error(what + ": expected a number for element " + std::to_string(index) + ", got " + got);
  }
  tokens_.seek(static_cast<std::size_t>(r.ptr - t_.data()), tokens_.line());
  return v;
}

long FoamFile::listSize(const std::string& what) {
  Token n;
  if (!tokens_.next(n)) throw error(what + ": expected the list size, got end of file");
  if (n.kind != Token::Kind::Number || n.number < 0 ||
      n.number != static_cast<double>(static_cast<long>(n.number)))
    throw InputError(path_, n.line, what + ": expected the list size, got '" + n.text + "'");
  return static_cast<long>(n.number);
}

std::vector<double> FoamFile::readScalars(int components, const std::string& what) {
  const long n = listSize(what);
  const auto count = static_cast<std::size_t>(n) * static_cast<std::size_t>(components);
  std::vector<double> v;
  skipSpace();
  if (tokens_.offset() < t_.size() && t_[tokens_.offset()] == '{') {  // N{value}: uniform list
    expect('{', what);
    std::vector<double> one(static_cast<std::size_t>(components));
    if (components > 1) expect('(', what);
    for (int c = 0; c < components; ++c) one[static_cast<std::size_t>(c)] = number(what, 0);
    if (components > 1) expect(')', what);
    expect('}', what);
    v.resize(count);
    for (std::size_t i = 0; i < count; ++i) v[i] = one[i % static_cast<std::size_t>(components)];
    return v;
  }
  expect('(', what);
  v.resize(count);
  if (binary_) {
    const std::size_t bytes = count * static_cast<std::size_t>(arch_.scalarBytes);
    const std::size_t p = tokens_.offset();
    if (t_.size() - p < bytes + 1)
      throw error(what + ": binary list of " + std::to_string(n) + " elements is truncated");
    if (arch_.scalarBytes == 8) {
      std::memcpy(v.data(), t_.data() + p, bytes);
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        float x;
        std::memcpy(&x, t_.data() + p + 4 * i, 4);
        v[i] = x;
      }
    }
    tokens_.seek(p + bytes, tokens_.line());
  } else {
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      if (components == 1) {
        v[i] = number(what, i);
        continue;
      }
      expect('(', what + " element " + std::to_string(i));
      for (int c = 0; c < components; ++c)
        v[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] = number(what, i);
      expect(')', what + " element " + std::to_string(i));
    }
  }
  expect(')', what + " (" + std::to_string(n) + " elements)");
  return v;
}

std::vector<std::int64_t> FoamFile::readLabels(const std::string& what) {
  const long n = listSize(what);
  std::vector<std::int64_t> v(static_cast<std::size_t>(n));
  expect('(', what);
  if (binary_) {
    const std::size_t bytes = v.size() * static_cast<std::size_t>(arch_.labelBytes);
    const std::size_t p = tokens_.offset();
    if (t_.size() - p < bytes + 1)
      throw error(what + ": binary list of " + std::to_string(n) + " labels is truncated");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (arch_.labelBytes == 4) {
        std::int32_t x;
        std::memcpy(&x, t_.data() + p + 4 * i, 4);
        v[i] = x;
      } else {
        std::memcpy(&v[i], t_.data() + p + 8 * i, 8);
      }
    }
    tokens_.seek(p + bytes, tokens_.line());
  } else {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = number(what, i);
      if (x != static_cast<double>(static_cast<std::int64_t>(x)))
        throw error(what + ": expected a whole number for element " + std::to_string(i));
      v[i] = static_cast<std::int64_t>(x);
    }
  }
  expect(')', what + " (" + std::to_string(n) + " labels)");
  return v;
}

void FoamFile::readFaces(std::vector<std::int32_t>& offsets, std::vector<std::int32_t>& labels,
                         const std::string& what) {
  const long n = listSize(what);
  offsets.assign(1, 0);
  offsets.reserve(static_cast<std::size_t>(n) + 1);
  labels.clear();
  labels.reserve(static_cast<std::size_t>(n) * 4);
  expect('(', what);
  for (long f = 0; f < n; ++f) {
    const double k = number(what + " face size", static_cast<std::size_t>(f));
    if (k < 3 || k != static_cast<double>(static_cast<long>(k)))
      throw error(what + ": face " + std::to_string(f) + " has " + std::to_string(k) +
                  " vertices, expected at least 3");
    expect('(', what + " face " + std::to_string(f));
    for (long i = 0; i < static_cast<long>(k); ++i)
      labels.push_back(static_cast<std::int32_t>(number(what, static_cast<std::size_t>(f))));
    expect(')', what + " face " + std::to_string(f));
    offsets.push_back(static_cast<std::int32_t>(labels.size()));
  }
  expect(')', what + " (" + std::to_string(n) + " faces)");
}

void FoamFile::skipValue(const std::string& key, long keyLine) {
  int depth = 0;
  Token v;
  int listComponents = 0;
  bool block = false;  // "key { ... }" ends at its '}', with no ';'
  for (bool first = true;; first = false) {
    if (!tokens_.next(v))
      throw InputError(path_, keyLine, "entry '" + key + "': expected ';' before end of file");
    if (v.kind == Token::Kind::Word && v.text.rfind("List<", 0) == 0 && v.text.back() == '>') {
      const std::string type = v.text.substr(5, v.text.size() - 6);
      listComponents = componentsOf(type);
      if (listComponents == 0)
        throw InputError(path_, v.line, "entry '" + key + "': unknown list type '" + v.text + "'");
      if (type == "label")
        readLabels("entry '" + key + "'");
      else
        readScalars(listComponents, "entry '" + key + "'");
      continue;
    }
    if (v.kind != Token::Kind::Punct) continue;
    if (first && v.text == "{") block = true;
    if (v.text == "(" || v.text == "[" || v.text == "{") ++depth;
    if (v.text == ")" || v.text == "]" || v.text == "}") --depth;
    if (depth < 0)
      throw InputError(path_, v.line, "entry '" + key + "': unbalanced '" + v.text + "'");
    if (depth == 0 && (v.text == ";" || (block && v.text == "}"))) return;
  }
}

}  // namespace wctgv::foam
