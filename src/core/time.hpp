// When two times are one time: the toolkit's times come from OpenFOAM's time directories (names
// of 6 to 17 digits), from controlDict's write interval multiplied out and from the scales'
// conversions, so equal times differ in the last digits. 1e-9 relative to the larger (and to 1,
// so that times near 0 compare absolutely) is OpenFOAM's own tolerance for time names, far
// below any write interval and far above the round-off.
#pragma once

#include <algorithm>
#include <cmath>

namespace wctgv {

inline bool sameTime(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace wctgv
