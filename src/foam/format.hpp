// Text pieces every OpenFOAM file the toolkit writes shares.
#pragma once

#include <string>

namespace wctgv::foam {

// The shortest text that reads back to exactly `value` (std::to_chars); "inf" for infinity.
std::string number(double value);

// The banner and FoamFile header. `format` is "ascii" or "binary"; binary adds the arch line
// (little-endian, 32-bit labels, 64-bit scalars), which is what the toolkit writes.
std::string header(const std::string& foamClass, const std::string& location,
                   const std::string& object, const std::string& format = "ascii",
                   const std::string& note = "");

}  // namespace wctgv::foam
