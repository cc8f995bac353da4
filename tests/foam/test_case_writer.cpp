#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/time.hpp"
#include "foam/case_fixture.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_reader.hpp"
#include "foam/scene_dict.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;
using fixture::small;

std::size_t entries(const std::string& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(CaseWriter, WritesTheCaseTheSceneDescribes) {
  TempDir tmp;
  const Scene scene = small();
  writeCase(tmp / "case", scene, false);
  for (const char* f :
       {"system/controlDict", "system/fvSchemes", "system/fvSolution", "system/wctgvDict",
        "constant/polyMesh/points", "constant/polyMesh/faces", "constant/polyMesh/owner",
        "constant/polyMesh/neighbour", "constant/polyMesh/boundary", "0/U", "0/p"})
    EXPECT_TRUE(fs::exists(tmp / ("case/" + std::string(f)))) << f;
  EXPECT_FALSE(fs::exists(tmp / "case/0/T")) << "sonicLiquidFoam needs no temperature";
  EXPECT_EQ(entries(tmp.path()), 1u) << "no staging directory left beside the case";
  // Every placeholder was substituted.
  for (const auto& e : fs::recursive_directory_iterator(tmp / "case/system"))
    EXPECT_EQ(readFile(e.path()).find('@'), std::string::npos) << e.path();
  const Scene back = readScene(tmp / "case");
  EXPECT_EQ(back.cells, 8);
  EXPECT_EQ(back.scales.pRef, 1e5);
}

TEST(CaseWriter, FieldsAreTheExactCellAveragesAtTheDimensionalScale) {
  TempDir tmp;
  const Scene scene = small();
  writeCase(tmp / "case", scene, false);
  const FieldFile U = readField(tmp / "case/0/U");
  const FieldFile p = readField(tmp / "case/0/p");
  ASSERT_EQ(U.size(), 64u);
  ASSERT_EQ(p.size(), 64u);
  const analytic::Solution exact(scene.solutionParameters());
  const double h = 1.0 / 8;
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 8; ++i) {
      const auto c = static_cast<std::size_t>(j * 8 + i);
      const auto r = exact.cellAverage((i + 0.5) * h, (j + 0.5) * h, h, h, 0.0);
      // Shortest round-trip text: the written value is the double we computed, bit for bit.
      EXPECT_EQ(U.values[3 * c], 2.0 * r.u);
      EXPECT_EQ(U.values[3 * c + 1], 2.0 * r.v);
      EXPECT_EQ(U.values[3 * c + 2], 0.0);
      EXPECT_EQ(p.values[c], 1e5 + 1000.0 * 4.0 * r.p);
    }
}

TEST(CaseWriter, BinaryHoldsTheSameValuesAsAscii) {
  TempDir tmp;
  writeCase(tmp / "a", small(FoamSolver::SonicLiquidFoam, FoamFormat::Ascii), false);
  writeCase(tmp / "b", small(FoamSolver::SonicLiquidFoam, FoamFormat::Binary), false);
  for (const char* f : {"0/U", "0/p"}) {
    const FieldFile a = readField(tmp / ("a/" + std::string(f)));
    const FieldFile b = readField(tmp / ("b/" + std::string(f)));
    EXPECT_EQ(a.values, b.values) << f;
  }
  EXPECT_NE(readFile(tmp / "b/0/U").find("arch        \"LSB;label=32;scalar=64\""),
            std::string::npos);
  // 8 bytes a value against ~20 characters of shortest round-trip text.
  EXPECT_LT(fs::file_size(tmp / "b/0/p"), fs::file_size(tmp / "a/0/p"));
}

TEST(CaseWriter, CellAveragesScaleTheClassicVortexBySincSquared) {
  TempDir tmp;
  Scene s = small();
  s.initialState = analytic::InitialState::Classic;
  writeCase(tmp / "avg", s, false);
  s.cellValue = CellValue::Centre;
  writeCase(tmp / "ctr", s, false);
  const auto a = readField(tmp / "avg/0/U").values, c = readField(tmp / "ctr/0/U").values;
  // u = sin(kx) cos(ky): averaging over h = 1/8 in both directions scales it by sinc(pi/8)^2.
  const double sinc = std::sin(M_PI / 8) / (M_PI / 8);
  int compared = 0;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (std::abs(c[k]) > 1e-12) {
      EXPECT_NEAR(a[k] / c[k], sinc * sinc, 1e-12) << k;
      ++compared;
    }
  EXPECT_EQ(compared, 128);
}

TEST(CaseWriter, RhoPimpleFoamGetsATemperatureField) {
  TempDir tmp;
  Scene s = small();
  s.solver = FoamSolver::RhoPimpleFoam;
  s.viscousForm = viscousFormOf(s.solver);
  writeCase(tmp / "case", s, false);
  const FieldFile T = readField(tmp / "case/0/T");
  EXPECT_TRUE(T.uniform);
  EXPECT_EQ(T.values, std::vector<double>{300.0});
  EXPECT_TRUE(fs::exists(tmp / "case/constant/thermophysicalProperties"));
}

TEST(CaseWriter, NeverReplacesAUsersCaseWithoutForce) {
  TempDir tmp;
  fs::create_directories(tmp / "case");
  { std::ofstream(tmp / "case/notes.txt") << "mine"; }
  expectError<IoError>([&] { writeCase(tmp / "case", small(), false); },
                       "case: exists and is not empty; pass --force to replace it");
  EXPECT_EQ(readFile(tmp / "case/notes.txt"), "mine");
  EXPECT_EQ(entries(tmp.path()), 1u);
  writeCase(tmp / "case", small(), true);
  EXPECT_FALSE(fs::exists(tmp / "case/notes.txt"));
  EXPECT_TRUE(fs::exists(tmp / "case/0/U"));
  EXPECT_EQ(entries(tmp.path()), 1u);
}

TEST(CaseWriter, AnEmptyDirectoryIsFilled) {
  TempDir tmp;
  fs::create_directories(tmp / "case");
  writeCase(tmp / "case", small(), false);
  EXPECT_TRUE(fs::exists(tmp / "case/0/p"));
}

TEST(CaseWriter, AFailureLeavesNothingBehind) {
  TempDir tmp;
  setenv("WCTGV_FOAMCASE_DIR", (tmp / "nowhere").c_str(), 1);
  expectError<IoError>([&] { writeCase(tmp / "case", small(), false); },
                       "nowhere/sonicLiquidFoam: template case not found");
  unsetenv("WCTGV_FOAMCASE_DIR");
  EXPECT_EQ(entries(tmp.path()), 0u);
}

TEST(CaseWriter, UnknownPlaceholderNamesTemplateFileAndLine) {
  TempDir tmp;
  fs::create_directories(tmp / "tpl/system");
  { std::ofstream(tmp / "tpl/system/controlDict") << "a 1;\nendTime @END_TIME@;\nb @BOGUS@;\n"; }
  expectError<InputError>(
      [&] { instantiateTemplate(tmp / "tpl", tmp / "out", templateValues(small())); },
      "tpl/system/controlDict:3: placeholder '@BOGUS@' has no value");
}

Scene longRun(int cells, double courant, double mach, double endTime, double writeInterval) {
  Scene s;
  s.cells = cells;
  s.courant = courant;
  s.scales.mach = mach;
  s.scales.reynolds = 100;
  s.endTime = endTime;
  s.writeInterval = writeInterval;
  return s;
}

std::vector<std::string> multiples(double interval, int count) {
  std::vector<std::string> names;
  char text[32];
  for (int k = 0; k <= count; ++k) {
    std::snprintf(text, sizeof text, "%.10g", k * interval);  // 0.15, not 0.15000000000000002
    names.push_back(text);
  }
  return names;
}

// OpenFOAM's names, as its arithmetic gives them: with the former 12 digits the names that
// sonicLiquidFoam v1912 wrote (measured: 24^2 to t = 6 wrote 5.999999999999 after "Increased the
// timePrecision from 12 to 13"; 4^2 at Ma 0.5, Courant 0.8 to t = 60 wrote 60.000000000001), and
// with the chosen digits the write times themselves.
TEST(CaseWriter, TheWrittenTimesAreNamedAsTheWriteTimes) {
  const Scene issue = longRun(24, 0.1, 0.1, 6, 0.5);
  auto former = multiples(0.5, 12);
  former.back() = "5.999999999999";
  EXPECT_EQ(writtenTimeNames(issue, 12), former);
  EXPECT_EQ(timePrecision(issue), 10);
  EXPECT_EQ(writtenTimeNames(issue, timePrecision(issue)), multiples(0.5, 12));

  const Scene coarse = longRun(4, 0.8, 0.5, 60, 10);
  EXPECT_EQ(writtenTimeNames(coarse, 12).back(), "60.000000000001");
  EXPECT_EQ(writtenTimeNames(coarse, timePrecision(coarse)), multiples(10, 6));

  // 48^2 to t = 8 by 0.05: 160 names, none of the sum's round-off.
  const Scene fine = longRun(48, 0.1, 0.1, 8, 0.05);
  EXPECT_EQ(writtenTimeNames(fine, timePrecision(fine)), multiples(0.05, 160));
}

// Write times that are no short decimals (the time scale L/U0 1/3): each name its own, and each
// the write time to 1e-9, as the case reader matches them.
TEST(CaseWriter, TimesOfAnotherScaleEachHaveANameOfTheirOwn) {
  Scene s = longRun(16, 0.2, 0.1, 2, 0.1);
  s.scales.velocity = 3;
  const int digits = timePrecision(s);
  EXPECT_GE(digits, 10);
  const auto names = writtenTimeNames(s, digits);
  ASSERT_EQ(names.size(), 21u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_TRUE(sameTime(std::stod(names[k]), s.scales.toTime(0.1 * static_cast<double>(k))))
        << names[k];
}

TEST(CaseWriter, ControlDictCarriesTheChosenTimePrecision) {
  TempDir tmp;
  const Scene scene = small();
  writeCase(tmp / "case", scene, false);
  EXPECT_NE(readFile(tmp / "case/system/controlDict")
                .find("\ntimePrecision   " + std::to_string(timePrecision(scene)) + ";\n"),
            std::string::npos);
}

TEST(CaseWriter, UnwritableParentIsAnIoError) {
  // A regular file where the parent directory should be: no permission trick, so it holds for
  // root as well.
  TempDir tmp;
  { std::ofstream(tmp / "file") << "x"; }
  expectError<IoError>([&] { writeCase(tmp / "file/case", small(), false); },
                       "file: cannot create directory");
  EXPECT_EQ(readFile(tmp / "file"), "x");
  EXPECT_EQ(entries(tmp.path()), 1u);
}

}  // namespace
}  // namespace wctgv::foam
