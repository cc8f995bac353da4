// The values of VTK's formats as doubles: the XML and legacy type names, their bytes in either
// byte order, and whitespace-separated ascii numbers. Shared by the XML (.vtp, .vtu) and legacy
// (.vtk) readers, which name the same types differently and store them alike.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/text.hpp"

namespace wctgv::particles::vtk {

enum class Kind { Int, UInt, Float };
struct Type {
  Kind kind;
  int size;  // bytes
};

std::optional<Type> xmlType(const std::string& name);  // Int8 ... Float64
std::optional<Type> legacyType(std::string name);      // char ... double, any case

constexpr bool hostLittle() {
  return true;  // x86-64 and arm64 Linux, the only hosts the toolkit builds on
}

template <class T>
T loadAs(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// `count` values of `type` from `bytes` (byte order: little-endian unless `big`).
void convert(const unsigned char* bytes, std::size_t count, Type type, bool big,
             std::vector<double>& out);

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

// The 1-based line of `pos` in `text`, for messages.
long lineAt(const std::string& text, std::size_t pos);

// The whole text as a count (a non-negative integer), bounded so that a corrupt one cannot ask
// for the moon; none otherwise.
std::optional<std::size_t> countOf(std::string_view text);

// Whitespace-separated ascii numbers in [p, end): exactly `count` of them. `fail(message)` throws.
template <class Fail>
void asciiValues(const char* p, const char* end, std::size_t count, std::vector<double>& out,
                 Fail fail) {
  out.clear();
  out.reserve(count);
  for (;;) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) break;
    if (out.size() == count) fail("more than " + std::to_string(count) + " values");
    if (*p == '+') ++p;
    double v = 0.0;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) {
      const char* stop = p;
      while (stop < end && !isSpace(*stop)) ++stop;
      fail("expected a number, found '" +
           printable(std::string_view(p, static_cast<std::size_t>(stop - p))) + "'");
    }
    out.push_back(v);
    p = r.ptr;
    if (p < end && !isSpace(*p)) {
      const char* stop = p;
      while (stop < end && !isSpace(*stop)) ++stop;
      fail("expected a number, found '" +
           printable(std::string_view(r.ptr - 1, static_cast<std::size_t>(stop - r.ptr + 1))) +
           "'");
    }
  }
  if (out.size() != count)
    fail(std::to_string(out.size()) + " values, expected " + std::to_string(count));
}

}  // namespace wctgv::particles::vtk
