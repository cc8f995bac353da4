#include <gtest/gtest.h>

#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "run/reference.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::run {
namespace {

using testing::expectError;
using testing::TempDir;

analytic::Parameters params(double mach) {
  return analytic::Parameters{mach * mach, 0.01, analytic::ViscousForm::D,
                              analytic::InitialState::WeaklyCompressible};
}

double centre(const metrics::Exact& e, double t) {
  return e.centrePressure(t);
}

TEST(ReferenceCache, SolvesOnceAndReusesWhileTheSceneIsUnchanged) {
  TempDir tmp;
  const std::string dir = tmp / "case";
  fs::create_directories(dir);
  const std::vector<double> times = {0.0, 0.05};
  std::ostringstream first, second, changed;
  const auto a = exactSolution(metrics::Against::Spectral, params(0.1), times, dir, first);
  EXPECT_NE(first.str().find("reference: spectral, 64^2 modes"), std::string::npos) << first.str();
  EXPECT_TRUE(fs::is_regular_file(referenceCachePath(dir, params(0.1))));
  const auto b = exactSolution(metrics::Against::Spectral, params(0.1), times, dir, second);
  EXPECT_NE(second.str().find("reused"), std::string::npos) << second.str();
  // Read back bit for bit.
  EXPECT_EQ(centre(*a, 0.05), centre(*b, 0.05));
  EXPECT_EQ(a->selfCheck(), b->selfCheck());
  EXPECT_LT(a->selfCheck(), kReferenceTolerance);
  // Another Mach number is another solution: solved again.
  const auto c = exactSolution(metrics::Against::Spectral, params(0.2), times, dir, changed);
  EXPECT_EQ(changed.str().find("reused"), std::string::npos) << changed.str();
  EXPECT_NE(centre(*a, 0.05), centre(*c, 0.05));
  // A time it was not computed for is an error, not a silent neighbour.
  expectError<InputError>([&] { c->centrePressure(0.07); },
                          "spectral reference: no solution at t = 0.07");
}

TEST(ReferenceCache, ADamagedCacheIsSolvedAgain) {
  TempDir tmp;
  const std::string dir = tmp / "case";
  fs::create_directories(dir + "/postProcessing/wctgv-reference");
  writeFileAtomic(referenceCachePath(dir, params(0.1)), "not cbor");
  std::ostringstream log;
  const auto e = exactSolution(metrics::Against::Spectral, params(0.1), {0.0}, dir, log);
  EXPECT_EQ(log.str().find("reused"), std::string::npos);
  EXPECT_NEAR(e->centrePressure(0.0), analytic::Solution(params(0.1)).centrePressure(0.0), 1e-13);
}

TEST(ReferenceCache, AnalyticNeedsNoCase) {
  std::ostringstream log;
  const auto e = exactSolution(metrics::Against::Analytic, params(0.1), {}, "/nonexistent", log);
  EXPECT_EQ(e->kind(), metrics::Against::Analytic);
  EXPECT_TRUE(log.str().empty());
  EXPECT_DOUBLE_EQ(e->centrePressure(0.3), analytic::Solution(params(0.1)).centrePressure(0.3));
}

}  // namespace
}  // namespace wctgv::run
