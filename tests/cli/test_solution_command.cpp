#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli/solution.hpp"
#include "core/error.hpp"
#include "support/expect_error.hpp"

namespace wctgv::cli {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(SolutionCommand, PrintsHeaderAndOnePoint) {
  SolutionOptions o;
  o.x = 0.1;
  o.y = 0.2;
  o.t = 0.25;
  o.mach = 0.1;
  o.reynolds = "100";
  o.viscous = "N";
  std::ostringstream out;
  runSolution(o, out);
  const auto l = lines(out.str());
  ASSERT_EQ(l.size(), 2u);
  EXPECT_EQ(l[0], "x,y,t,u,v,p,rho,omega");
  // The N row of the reference table of docs/solution.md.
  const double expected[] = {0.1,
                             0.2,
                             0.25,
                             1.490100377654e-01,
                             -6.316292708896e-01,
                             -8.437575125452e-02,
                             9.991562424875e-01,
                             5.764482304708e+00};
  std::istringstream row(l[1]);
  for (double e : expected) {
    std::string cell;
    ASSERT_TRUE(std::getline(row, cell, ','));
    EXPECT_NEAR(std::stod(cell), e, 1e-12 * std::abs(e)) << cell;
  }
  std::string extra;
  EXPECT_FALSE(std::getline(row, extra, ',')) << "more than 8 columns";
}

TEST(SolutionCommand, GridPrintsEveryCellCentreRowByRow) {
  SolutionOptions o;
  o.grid = 3;
  o.reynolds = "inf";
  std::ostringstream out;
  runSolution(o, out);
  const auto l = lines(out.str());
  ASSERT_EQ(l.size(), 10u);
  EXPECT_EQ(l[1].substr(0, 36), "0.166666666666667,0.166666666666667,");
  EXPECT_EQ(l[2].substr(0, 22), "0.5,0.166666666666667,");
  EXPECT_EQ(l[9].substr(0, 36), "0.833333333333333,0.833333333333333,");
}

TEST(SolutionCommand, RejectsBadValuesWithTheFlagName) {
  using wctgv::testing::expectError;
  SolutionOptions o;
  o.reynolds = "-3";
  expectError<UsageError>(
      [&] {
        std::ostringstream out;
        runSolution(o, out);
      },
      "--reynolds: expected a number > 0 or 'inf', got '-3'");
  o = SolutionOptions{};
  o.mach = 0;
  expectError<UsageError>(
      [&] {
        std::ostringstream out;
        runSolution(o, out);
      },
      "mach: expected a value in (0, 1), got 0");
  o = SolutionOptions{};
  o.t = -1;
  expectError<UsageError>(
      [&] {
        std::ostringstream out;
        runSolution(o, out);
      },
      "--t: expected a time >= 0, got -1");
}

}  // namespace
}  // namespace wctgv::cli
