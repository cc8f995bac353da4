#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "scene/scales.hpp"
#include "support/expect_error.hpp"

namespace wctgv {
namespace {

Scales water() {
  Scales s;
  s.length = 0.2;
  s.velocity = 0.5;
  s.density = 998.0;
  s.pRef = 101325.0;
  s.mach = 0.1;
  s.reynolds = 100.0;
  return s;
}

TEST(Scales, DerivedQuantities) {
  const Scales s = water();
  EXPECT_DOUBLE_EQ(s.eps(), 0.01);
  EXPECT_DOUBLE_EQ(s.nu(), 0.01);
  EXPECT_DOUBLE_EQ(s.soundSpeed(), 5.0);
  EXPECT_DOUBLE_EQ(s.compressibility(), 1.0 / 25.0);
  EXPECT_DOUBLE_EQ(s.kinematicViscosity(), 0.5 * 0.2 / 100.0);
  EXPECT_DOUBLE_EQ(s.dynamicViscosity(), 998.0 * 1e-3);
  EXPECT_DOUBLE_EQ(s.timeScale(), 0.4);
  EXPECT_DOUBLE_EQ(s.pressureScale(), 998.0 * 0.25);
}

TEST(Scales, InviscidHasZeroViscosity) {
  Scales s = water();
  s.reynolds = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(s.isInviscid());
  EXPECT_EQ(s.nu(), 0.0);
  EXPECT_EQ(s.dynamicViscosity(), 0.0);
}

TEST(Scales, RoundTripIsIdentity) {
  const Scales s = water();
  for (double v : {-0.73, 0.0, 0.5, 3.25}) {
    EXPECT_NEAR(s.fromTime(s.toTime(v)), v, 1e-15);
    EXPECT_NEAR(s.fromLength(s.toLength(v)), v, 1e-15);
    EXPECT_NEAR(s.fromVelocity(s.toVelocity(v)), v, 1e-15);
    // p_ref = 101325 against rho0 U0^2 = 249.5 loses log10(406) digits in the round trip.
    EXPECT_NEAR(s.fromPressure(s.toPressure(v)), v, 1e-12);
    EXPECT_NEAR(s.fromDensity(s.toDensity(v)), v, 1e-15);
    EXPECT_NEAR(s.fromVorticity(s.toVorticity(v)), v, 1e-15);
  }
  EXPECT_DOUBLE_EQ(s.toPressure(1.0), 101325.0 + 249.5);
  EXPECT_DOUBLE_EQ(s.toTime(1.0), 0.4);
}

TEST(Scales, ValidateNamesTheBadParameter) {
  using wctgv::testing::expectError;
  Scales s = water();
  s.mach = 1.2;
  expectError<UsageError>([&] { s.validate(); }, "mach: expected a value in (0, 1), got 1.2");
  s = water();
  s.reynolds = -5;
  expectError<UsageError>([&] { s.validate(); }, "reynolds: expected a value > 0 or inf, got -5");
  s = water();
  s.length = 0;
  expectError<UsageError>([&] { s.validate(); }, "length: expected a finite value > 0, got 0");
  s = water();
  s.density = std::nan("");
  expectError<UsageError>([&] { s.validate(); }, "density: expected a finite value > 0, got nan");
}

}  // namespace
}  // namespace wctgv
