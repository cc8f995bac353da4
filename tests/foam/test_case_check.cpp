#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "foam/case_check.hpp"
#include "foam/case_fixture.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_writer.hpp"
#include "foam/format.hpp"
#include "foam/scene_dict.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using fixture::setEntry;
using fixture::small;
using wctgv::testing::expectError;
using wctgv::testing::TempDir;

std::vector<std::string> check(const std::string& dir) {
  return checkCase(CaseReader(dir), readScene(dir), {sceneDictPath(dir), true});
}

TEST(CaseCheck, ACaseAsInitWroteItPassesWithoutWarnings) {
  for (const FoamSolver solver : {FoamSolver::SonicLiquidFoam, FoamSolver::RhoPimpleFoam})
    for (const FoamFormat format : {FoamFormat::Ascii, FoamFormat::Binary})
      for (const auto state :
           {analytic::InitialState::WeaklyCompressible, analytic::InitialState::Classic})
        for (const CellValue value : {CellValue::Average, CellValue::Centre}) {
          TempDir tmp;
          Scene s = small(solver, format);
          s.initialState = state;
          s.cellValue = value;
          writeCase(tmp / "c", s, false);
          EXPECT_EQ(check(tmp / "c"), std::vector<std::string>{})
              << toString(solver) << " " << toString(format);
        }
}

TEST(CaseCheck, ADifferentMeshThanTheScenesIsAnError) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  writeCase(dir, small(), false);
  Scene s = readScene(dir);
  s.cells = 16;
  writeScene(dir, s);
  expectError<InputError>([&] { check(dir); },
                          dir + "/constant/polyMesh: 64 cells (8x8), but the scene (" + dir +
                              "/system/wctgvDict) has cells 16 (256 cells)");
  s.cells = 8;
  s.scales.length = 1.0;
  writeScene(dir, s);
  expectError<InputError>([&] { check(dir); },
                          dir +
                              "/constant/polyMesh/points: the domain is [0, 0.5] x [0, 0.5], "
                              "but the scene (" +
                              dir + "/system/wctgvDict) has length 1 (the square [0, 1]^2)");
}

TEST(CaseCheck, ANonUniformMeshIsAnError) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  // The lattice's interior line x = 2h moved by a tenth of a cell: still N^2 cells on [0, L]^2.
  PolyMesh m = periodicSquare(s.cells, s.scales.length);
  const double h = s.scales.length / s.cells;
  for (std::size_t p = 0; p < m.points.size(); p += 3)
    if (std::abs(m.points[p] - 2 * h) < 1e-12) m.points[p] += 0.1 * h;
  writePolyMesh(dir + "/constant/polyMesh", m, s.format);
  expectError<InputError>([&] { check(dir); },
                          "is not a cell of the uniform 8x8 lattice of the "
                          "scene (" +
                              dir + "/system/wctgvDict) (cell size 0.0625)");
}

TEST(CaseCheck, CyclicFacesThatDoNotFaceEachOtherAreAnError) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  PolyMesh m = periodicSquare(s.cells, s.scales.length);
  // Two faces of the left patch swapped: its faces no longer pair in order with the right's.
  const Patch& left = *std::find_if(m.patches.begin(), m.patches.end(),
                                    [](const Patch& p) { return p.name == "left"; });
  const auto a = static_cast<std::size_t>(left.start), b = a + 1;
  std::vector<label> fa(m.faceLabels.begin() + m.faceOffsets[a],
                        m.faceLabels.begin() + m.faceOffsets[a + 1]);
  std::vector<label> fb(m.faceLabels.begin() + m.faceOffsets[b],
                        m.faceLabels.begin() + m.faceOffsets[b + 1]);
  ASSERT_EQ(fa.size(), fb.size());
  std::copy(fb.begin(), fb.end(), m.faceLabels.begin() + m.faceOffsets[a]);
  std::copy(fa.begin(), fa.end(), m.faceLabels.begin() + m.faceOffsets[b]);
  std::swap(m.owner[a], m.owner[b]);
  writePolyMesh(dir + "/constant/polyMesh", m, s.format);
  expectError<InputError>([&] { check(dir); },
                          dir +
                              "/constant/polyMesh/boundary: cyclic patch 'left' face 0 and its "
                              "partner on 'right' are (0.5, -0.0625) apart, not one domain "
                              "length (0.5) across");
}

TEST(CaseCheck, APhysicalPropertyOtherThanTheScenesIsAnError) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  writeCase(dir, small(), false);
  const std::string scene = "the scene (" + dir + "/system/wctgvDict)";
  // mu = rho0 U0 L / Re = 1000 * 2 * 0.5 / 50 = 20.
  setEntry(dir + "/constant/transportProperties", "mu", "0.05");
  expectError<InputError>([&] { check(dir); }, dir +
                                                   "/constant/transportProperties:19: entry "
                                                   "'mu': 0.05, but " +
                                                   scene + " gives 20");
  // The old form with a name and dimensions reads the same value.
  setEntry(dir + "/constant/transportProperties", "mu", "mu [1 -1 -1 0 0 0 0] 20");
  EXPECT_EQ(check(dir), std::vector<std::string>{});
  // psi = (Ma/U0)^2 = 0.01.
  setEntry(dir + "/constant/thermodynamicProperties", "psi", "0.0100001");
  expectError<InputError>([&] { check(dir); },
                          "entry 'psi': 0.0100001, but " + scene + " gives 0.01");
}

TEST(CaseCheck, RhoPimpleFoamsThermophysicalDictionaryIsChecked) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  writeCase(dir, small(FoamSolver::RhoPimpleFoam), false);
  const std::string file = dir + "/constant/thermophysicalProperties";
  setEntry(file, "        gamma", "1.4");
  expectError<InputError>([&] { check(dir); },
                          "entry 'mixture/equationOfState/gamma': 1.4, but the scene (" + dir +
                              "/system/wctgvDict) gives 1");
  setEntry(file, "        gamma", "1");
  setEntry(file, "    equationOfState", "perfectFluid");
  expectError<InputError>([&] { check(dir); },
                          "entry 'thermoType/equationOfState': perfectFluid, "
                          "but the scene (" +
                              dir + "/system/wctgvDict) gives adiabaticPerfectFluid");
}

TEST(CaseCheck, ADifferentTimeStepIsAWarningNotAnError) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  setEntry(dir + "/system/controlDict", "deltaT", "1e-5");
  const std::string expected = number(s.scales.toTime(foam::timeStep(s)));
  EXPECT_EQ(check(dir), std::vector<std::string>{dir +
                                                 "/system/controlDict:32: entry 'deltaT': "
                                                 "1e-5, but the scene (" +
                                                 dir + "/system/wctgvDict) gives " + expected});
}

TEST(CaseCheck, TheInitialFieldsMustBeTheScenesTo1e12) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  const std::vector<VolField> fields = initialFields(s);
  double largest = 0;
  for (double v : fields[1].values) largest = std::max(largest, std::abs(v));
  // p is about p_ref = 1e5: 1e-13 of it passes, 1e-11 of it (1e-6 Pa, 1e-9 of rho0 U0^2) not.
  for (const double shift : {1e-13, 1e-11}) {
    VolField p = fields[1];
    p.values[5] += shift * largest;
    writeVolField(dir + "/0", "0", p, s.format);
    if (shift < 1e-12) {
      EXPECT_EQ(check(dir), std::vector<std::string>{});
    } else {
      expectError<InputError>([&] { check(dir); },
                              dir + "/0/p: internalField cell 5: " + shortestText(p.values[5]) +
                                  ", but the initial state of the "
                                  "scene (" +
                                  dir +
                                  "/system/wctgvDict) (wc, cellValue average) "
                                  "gives " +
                                  shortestText(fields[1].values[5]));
    }
  }
  writeVolField(dir + "/0", "0", fields[1], s.format);
  // The classic state claimed in wctgvDict, the wc state on disk.
  Scene classic = s;
  classic.initialState = analytic::InitialState::Classic;
  writeScene(dir, classic);
  expectError<InputError>([&] { check(dir); }, "(classic, cellValue average) gives");
}

TEST(CaseCheck, TimesTheSolverWroteAreNotCheckedOnlyZero) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  VolField U = initialFields(s)[0];
  for (double& v : U.values) v *= 0.9;  // as a viscous decay would leave it
  fs::create_directories(dir + "/0.05");
  writeVolField(dir + "/0.05", "0.05", U, s.format);
  EXPECT_EQ(check(dir), std::vector<std::string>{});
  fs::remove_all(dir + "/0");
  expectError<IoError>([&] { check(dir); }, dir +
                                                "/0: no initial fields, where the scene's "
                                                "initial state is checked (`wctgv init` writes "
                                                "them)");
}

TEST(CaseCheck, ASceneFromFlagsChecksTheMeshAndConstantOnly) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  Scene s = small();
  writeCase(dir, s, false);
  setEntry(dir + "/system/controlDict", "deltaT", "1e-5");
  writeVolField(dir + "/0", "0", initialFields(small())[1], s.format);
  const CaseReader reader(dir);
  EXPECT_EQ(checkCase(reader, s, {"the flags", false}), std::vector<std::string>{});
  s.scales.reynolds = 100;
  expectError<InputError>(
      [&] {
        checkCase(reader, s, {"the flags", false});
      },
      "entry 'mu': 20, but the scene (the flags) gives 10");
}

}  // namespace
}  // namespace wctgv::foam
