#include "scene/scales.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv {
namespace {
void require(bool ok, const char* key, const char* flag, const char* expected, double value) {
  if (!ok)
    throw InvalidParameter(
        key, std::string(flag) + ": expected " + expected + ", got " + shortestText(value));
}
}  // namespace

void Scales::validate() const {
  require(std::isfinite(length) && length > 0.0, "length", "length", "a finite value > 0", length);
  require(std::isfinite(velocity) && velocity > 0.0, "velocity", "velocity", "a finite value > 0",
          velocity);
  require(std::isfinite(density) && density > 0.0, "density", "density", "a finite value > 0",
          density);
  require(std::isfinite(pRef), "pRef", "p-ref", "a finite value", pRef);
  require(mach > 0.0 && mach < 1.0, "mach", "mach", "a value in (0, 1)", mach);
  require(reynolds > 0.0 && !std::isnan(reynolds), "reynolds", "reynolds", "a value > 0 or inf",
          reynolds);
}

}  // namespace wctgv
