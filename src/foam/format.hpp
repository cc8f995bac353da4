// Text pieces every OpenFOAM file the toolkit writes shares.
#pragma once

#include <charconv>
#include <string>

namespace wctgv::foam {

// The shortest text that reads back to exactly `value` (std::to_chars): exact, and shorter than
// %.17g. "inf" for infinity (the Reynolds number of an inviscid scene).
inline char* appendNumber(char* out, double value) {
  return std::to_chars(out, out + 32, value).ptr;
}
std::string number(double value);

// The banner and FoamFile header. `format` is "ascii" or "binary"; binary adds the arch line
// (little-endian, 32-bit labels, 64-bit scalars), which is what the toolkit writes.
std::string header(const std::string& foamClass, const std::string& location,
                   const std::string& object, const std::string& format = "ascii",
                   const std::string& note = "");

}  // namespace wctgv::foam
