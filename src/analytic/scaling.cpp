#include "analytic/scaling.hpp"

#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace wctgv::analytic {
namespace {
std::string show(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
void require(bool ok, const char* name, const char* expected, double value) {
  if (!ok) throw UsageError(std::string(name) + ": expected " + expected + ", got " + show(value));
}
}  // namespace

void Scales::validate() const {
  require(std::isfinite(length) && length > 0.0, "length", "a finite value > 0", length);
  require(std::isfinite(velocity) && velocity > 0.0, "velocity", "a finite value > 0", velocity);
  require(std::isfinite(density) && density > 0.0, "density", "a finite value > 0", density);
  require(std::isfinite(pRef), "p-ref", "a finite value", pRef);
  require(mach > 0.0 && mach < 1.0, "mach", "a value in (0, 1)", mach);
  require(reynolds > 0.0 && !std::isnan(reynolds), "reynolds", "a value > 0 or inf", reynolds);
}

}  // namespace wctgv::analytic
