#include "foam/foam_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/fs.hpp"
#include "core/text.hpp"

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
  int code = Z_OK;
  gzerror(f, &code);
  // gzclose_r reports a missing or bad gzip trailer: a truncated file.
  if (gzclose(f) != Z_OK || (code != Z_OK && code != Z_STREAM_END))
    throw InputError(path + ": truncated or corrupt gzip data");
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

// The file mapped read-only: its bytes come straight from the page cache, with no copy and no
// zero-filled buffer to fault in (which dominated reading a 1024^2 binary case).
std::shared_ptr<const void> mapFile(const std::string& path, std::size_t& size) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw IoError(path + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    ::close(fd);
    throw IoError(path + ": cannot stat: " + std::strerror(errno));
  }
  size = static_cast<std::size_t>(st.st_size);
  if (size == 0) {
    ::close(fd);
    return std::make_shared<std::string>();
  }
  void* addr = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
  ::close(fd);
  if (addr == MAP_FAILED) throw IoError(path + ": cannot map: " + std::strerror(errno));
  return std::shared_ptr<const void>(
      addr, [size](const void* a) { ::munmap(const_cast<void*>(a), size); });
}

std::shared_ptr<const void> own(std::string text, std::string_view& view) {
  auto s = std::make_shared<const std::string>(std::move(text));
  view = *s;
  return s;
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
  std::string_view view;
  if (!std::filesystem::exists(path, ec) && std::filesystem::exists(path + ".gz", ec)) {
    auto storage = own(gunzip(path + ".gz"), view);
    return FoamFile(std::move(storage), view, path + ".gz");
  }
  if (!std::filesystem::exists(path, ec)) throw IoError(path + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError(path + ": is not a regular file (a directory?)");
  std::size_t size = 0;
  auto storage = mapFile(path, size);
  view =
      size ? std::string_view(static_cast<const char*>(storage.get()), size) : std::string_view();
  return FoamFile(std::move(storage), view, path);
}

FoamFile FoamFile::fromText(std::string text, const std::string& path) {
  std::string_view view;
  auto storage = own(std::move(text), view);
  return FoamFile(std::move(storage), view, path);
}

FoamFile::FoamFile(std::shared_ptr<const void> storage, std::string_view text, std::string path)
    : storage_(std::move(storage)), t_(text), path_(std::move(path)), tokens_(t_, path_) {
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
    throw error(what + ": expected '" + std::string(1, c) + "', got '" +
                printable(t_.substr(p, 1)) + "'");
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
        p >= t_.size() ? "end of file (truncated?)" : "'" + printable(t_.substr(p, 12)) + "'";
    throw error(what + ": expected a number for element " + std::to_string(index) + ", got " + got);
  }
  tokens_.seek(static_cast<std::size_t>(r.ptr - t_.data()), tokens_.line());
  return v;
}

long FoamFile::listSize(const std::string& what) {
  Token n;
  if (!tokens_.next(n)) throw error(what + ": expected the list size, got end of file");
  // Range first, written to be false for NaN: converting an out-of-range double to an integer
  // is undefined behaviour (found by the fuzzer).
  if (n.kind != Token::Kind::Number || !(n.number >= 0 && n.number <= 2147483647.0) ||
      n.number != std::floor(n.number))
    throw InputError(path_, n.line,
                     what + ": expected a list size in [0, 2^31), got '" + n.text + "'");
  return static_cast<long>(n.number);
}

void FoamFile::requireBytes(std::size_t elements, std::size_t bytesEach, const std::string& what) {
  // Every element takes at least bytesEach bytes (binary) or one character (ascii): a size the
  // rest of the file cannot hold is a corrupt or truncated file, found before any allocation.
  const std::size_t left = t_.size() - std::min(t_.size(), tokens_.offset());
  if (elements > left / bytesEach)
    throw error(what + ": a list of " + std::to_string(elements) + " elements cannot fit in the " +
                std::to_string(left) + " bytes left in the file (truncated?)");
}

// The one list reader: "N ( ... )", ascii or binary, and where `uniform` "N{value}". `binaryValue`
// decodes element i from `binaryBytes` bytes, `asciiValue` reads element i's next number; each
// checks its value. `noun` names the elements in the messages.
template <class T, class Binary, class Ascii>
std::vector<T> FoamFile::readList(int components, const std::string& what, bool uniform,
                                  std::size_t maxUniform, const char* noun,
                                  std::size_t binaryBytes, Binary binaryValue, Ascii asciiValue) {
  const long n = listSize(what);
  const auto count = static_cast<std::size_t>(n) * static_cast<std::size_t>(components);
  std::vector<T> v;
  skipSpace();
  if (uniform && tokens_.offset() < t_.size() && t_[tokens_.offset()] == '{') {
    if (static_cast<std::size_t>(n) > maxUniform)
      throw error(what + ": uniform list of " + std::to_string(n) + " elements, more than the " +
                  std::to_string(maxUniform) + " expected");
    expect('{', what);
    std::vector<T> one(static_cast<std::size_t>(components));
    if (components > 1) expect('(', what);
    for (int c = 0; c < components; ++c) one[static_cast<std::size_t>(c)] = asciiValue(0);
    if (components > 1) expect(')', what);
    expect('}', what);
    v.resize(count);
    for (std::size_t i = 0; i < count; ++i) v[i] = one[i % static_cast<std::size_t>(components)];
    return v;
  }
  expect('(', what);
  requireBytes(count, binary_ ? binaryBytes : 1, what);
  // Filled by push_back, never zero-filled first: for large lists the first touch of each page
  // is the cost that matters.
  v.reserve(count);
  if (binary_) {
    const std::size_t bytes = count * binaryBytes;
    const std::size_t p = tokens_.offset();
    if (t_.size() - p < bytes + 1)
      throw error(what + ": binary list of " + std::to_string(n) + " " + noun + " is truncated");
    for (std::size_t i = 0; i < count; ++i)
      v.push_back(binaryValue(t_.data() + p + binaryBytes * i, i));
    tokens_.seek(p + bytes, tokens_.line());
  } else {
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      if (components == 1) {
        v.push_back(asciiValue(i));
        continue;
      }
      expect('(', what + " element " + std::to_string(i));
      for (int c = 0; c < components; ++c) v.push_back(asciiValue(i));
      expect(')', what + " element " + std::to_string(i));
    }
  }
  expect(')', what + " (" + std::to_string(n) + " " + noun + ")");
  return v;
}

std::vector<double> FoamFile::readScalars(int components, const std::string& what,
                                          std::size_t maxUniform) {
  const bool doubles = arch_.scalarBytes == 8;
  return readList<double>(
      components, what, true, maxUniform, "elements", static_cast<std::size_t>(arch_.scalarBytes),
      [doubles](const char* p, std::size_t) {
        if (doubles) {
          double x;
          std::memcpy(&x, p, 8);
          return x;
        }
        float x;
        std::memcpy(&x, p, 4);
        return static_cast<double>(x);
      },
      [&](std::size_t i) { return number(what, i); });
}

std::vector<std::int32_t> FoamFile::readLabels(const std::string& what) {
  auto inRange = [&](std::int64_t x, std::size_t i) {
    if (x < 0 || x > 2147483647)
      throw error(what + ": label " + std::to_string(x) + " at index " + std::to_string(i) +
                  " is out of range");
    return static_cast<std::int32_t>(x);
  };
  const bool narrow = arch_.labelBytes == 4;
  return readList<std::int32_t>(
      1, what, false, 0, "labels", static_cast<std::size_t>(arch_.labelBytes),
      [&](const char* p, std::size_t i) {
        if (narrow) {
          std::int32_t x;
          std::memcpy(&x, p, 4);
          return inRange(x, i);
        }
        std::int64_t x;
        std::memcpy(&x, p, 8);
        return inRange(x, i);
      },
      [&](std::size_t i) {
        const double x = number(what, i);
        // Range before the conversion to an integer, which is undefined behaviour outside it
        // (fuzzer: 1.5e19 in an ascii labelList); false for NaN too.
        if (!(x >= 0 && x <= 2147483647.0))
          throw error(what + ": label " + shortestText(x) + " at index " + std::to_string(i) +
                      " is out of range");
        if (x != std::floor(x))
          throw error(what + ": expected a whole number for element " + std::to_string(i));
        return inRange(static_cast<std::int64_t>(x), i);
      });
}

void FoamFile::readFaces(std::vector<std::int32_t>& offsets, std::vector<std::int32_t>& labels,
                         const std::string& what) {
  const long n = listSize(what);
  offsets.assign(1, 0);
  labels.clear();
  expect('(', what);
  requireBytes(static_cast<std::size_t>(n), 8, what);  // "3(a b c)" at the least
  offsets.reserve(static_cast<std::size_t>(n) + 1);
  labels.reserve(static_cast<std::size_t>(n) * 4);
  for (long f = 0; f < n; ++f) {
    const double k = number(what + " face size", static_cast<std::size_t>(f));
    if (!(k >= 3 && k <= 1e6) || k != std::floor(k))
      throw error(what + ": face " + std::to_string(f) + " has " + shortestText(k) +
                  " vertices, expected a whole number >= 3");
    expect('(', what + " face " + std::to_string(f));
    for (long i = 0; i < static_cast<long>(k); ++i) {
      const double x = number(what, static_cast<std::size_t>(f));
      if (!(x >= 0 && x <= 2147483647.0) || x != std::floor(x))
        throw error(what + ": face " + std::to_string(f) + " has the point label " +
                    shortestText(x) + ", expected a whole number in [0, 2^31)");
      labels.push_back(static_cast<std::int32_t>(x));
    }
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
