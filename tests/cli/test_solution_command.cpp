#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "cli/solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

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

// The terms as docs/solution.md states them, written out here rather than taken from the code.
struct DocTerms {
  double P0, P2, P3, P4, W0, W3;
};
DocTerms docTerms(double x, double y, double nu, char form) {
  const double pi = 3.14159265358979323846, k = 2 * pi, X = k * x, Y = k * y;
  const double c2X = std::cos(2 * X), c2Y = std::cos(2 * Y), c4X = std::cos(4 * X),
               c4Y = std::cos(4 * Y);
  const double cV = form == 'D' ? pi / 10 : form == 'N' ? -pi / 15 : pi / 5;
  DocTerms t;
  t.P0 = (c2X + c2Y) / 4;
  t.P2 = form == 'N' ? (4 * pi * pi * nu * nu / 3) * (c2X + c2Y) : 0.0;
  t.P3 = nu * cV * (std::cos(3 * X) * std::cos(Y) - std::cos(X) * std::cos(3 * Y));
  t.P4 = (31.0 / 6080) * (c2X + c2Y - c4X - c4Y) + (159.0 / 1520) * c2X * c2Y -
         (1.0 / 190) * (c2X * c4Y + c4X * c2Y);
  t.W0 = 2 * k * std::sin(X) * std::sin(Y);
  t.W3 = (7 * k / 3040) * (54 * std::sin(3 * X) * std::sin(3 * Y) +
                           10 * (std::sin(X) * std::sin(3 * Y) + std::sin(3 * X) * std::sin(Y)));
  return t;
}

TEST(SolutionCommand, TermsAreTheDocumentsFormulasOnTheGrid) {
  wctgv::testing::TempDir tmp;
  for (char form : {'D', 'N', 'K'}) {
    SolutionOptions o;
    o.grid = 5;
    o.reynolds = "50";
    o.viscous = std::string(1, form);
    o.terms = tmp / std::string("terms-") + form;
    std::ostringstream out;
    writeTerms(o, out);
    EXPECT_EQ(out.str().rfind("terms: " + o.terms, 0), 0u) << out.str();
    ASSERT_EQ(kTermNames, (std::vector<std::string>{"P0", "P2", "P3", "P4", "W0", "W3"}));
    for (std::size_t n = 0; n < kTermNames.size(); ++n) {
      const auto l = lines(readFile(o.terms + "/" + kTermNames[n] + ".csv"));
      ASSERT_EQ(l.size(), 26u) << kTermNames[n];
      EXPECT_EQ(l[0], "x,y," + kTermNames[n]);
      // Row j * 5 + i + 1 is the cell centre ((i + 0.5)/5, (j + 0.5)/5): check a few.
      for (int row : {1, 2, 8, 13, 25}) {
        const int i = (row - 1) % 5, j = (row - 1) / 5;
        const double x = (i + 0.5) / 5, y = (j + 0.5) / 5;
        const DocTerms d = docTerms(x, y, 1.0 / 50, form);
        const double want[] = {d.P0, d.P2, d.P3, d.P4, d.W0, d.W3};
        std::istringstream cells(l[static_cast<std::size_t>(row)]);
        std::string cx, cy, cv;
        std::getline(cells, cx, ',');
        std::getline(cells, cy, ',');
        std::getline(cells, cv, ',');
        EXPECT_NEAR(std::stod(cx), x, 1e-14);
        EXPECT_NEAR(std::stod(cy), y, 1e-14);
        // formatNumber keeps 15 significant digits.
        EXPECT_NEAR(std::stod(cv), want[n], 1e-13 * (1 + std::abs(want[n])))
            << form << " " << kTermNames[n] << " at (" << x << ", " << y << ")";
      }
    }
  }
}

TEST(SolutionCommand, TermsRecombineIntoTheFields) {
  // p = F^2 P0 + eps (F^2 P2 + F^3 P3 + F^4 P4) and omega = F W0 + eps F^3 W3 at a point.
  SolutionOptions o;
  o.mach = 0.1;
  o.reynolds = "100";
  o.viscous = "N";
  o.t = 0.25;
  const analytic::Solution s(solutionParameters(o));
  const double F = s.decay(o.t), eps = 0.01;
  const analytic::Terms t = s.terms(0.1, 0.2);
  const analytic::PointValues v = s.at(0.1, 0.2, o.t);
  EXPECT_NEAR(F * F * t.P0 + eps * (F * F * t.P2 + F * F * F * t.P3 + F * F * F * F * t.P4), v.p,
              1e-15);
  EXPECT_NEAR(F * t.W0 + eps * F * F * F * t.W3, v.omega, 1e-14);
}

TEST(SolutionCommand, TermsRefuseToReplaceADirectoryWithoutForce) {
  using wctgv::testing::expectError;
  wctgv::testing::TempDir tmp;
  SolutionOptions o;
  o.grid = 2;
  o.terms = tmp.path();
  writeFileAtomic(tmp / "keep.txt", "x");
  std::ostringstream out;
  expectError<IoError>([&] { writeTerms(o, out); },
                       tmp.path() + ": exists and is not empty; pass --force to replace it");
  o.force = true;
  writeTerms(o, out);
  EXPECT_TRUE(fs::exists(tmp / "P4.csv"));
  EXPECT_FALSE(fs::exists(tmp / "keep.txt"));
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
