#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/text.hpp"
#include "foam/case_check.hpp"
#include "foam/case_fixture.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_scene.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_writer.hpp"
#include "foam/scene_dict.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using fixture::setEntry;
using fixture::small;
using wctgv::testing::expectError;
using wctgv::testing::TempDir;

TEST(CaseScene, ACaseWithoutWctgvDictGivesItsSceneFromItsFiles) {
  for (const FoamSolver solver : {FoamSolver::SonicLiquidFoam, FoamSolver::RhoPimpleFoam})
    for (const auto state :
         {analytic::InitialState::WeaklyCompressible, analytic::InitialState::Classic})
      for (const CellValue value : {CellValue::Average, CellValue::Centre}) {
        TempDir tmp;
        const std::string dir = tmp / "c";
        Scene s = small(solver, FoamFormat::Binary);
        s.initialState = state;
        s.cellValue = value;
        writeCase(dir, s, false);
        fs::remove(sceneDictPath(dir));
        const Scene r = sceneFromCaseFiles(CaseReader(dir));
        SCOPED_TRACE(std::string(toString(solver)) + " " + analytic::toString(state) + " " +
                     toString(value));
        EXPECT_EQ(r.cells, s.cells);
        EXPECT_EQ(r.solver, s.solver);
        EXPECT_EQ(r.viscousForm, s.viscousForm);
        EXPECT_EQ(r.initialState, s.initialState);
        EXPECT_EQ(r.cellValue, s.cellValue);
        EXPECT_EQ(r.format, s.format);
        for (const auto& [got, want] :
             std::vector<std::pair<double, double>>{{r.scales.length, s.scales.length},
                                                    {r.scales.velocity, s.scales.velocity},
                                                    {r.scales.density, s.scales.density},
                                                    {r.scales.pRef, s.scales.pRef},
                                                    {r.scales.mach, s.scales.mach},
                                                    {r.scales.reynolds, s.scales.reynolds},
                                                    {r.endTime, s.endTime},
                                                    {r.writeInterval, s.writeInterval}})
          EXPECT_NEAR(got, want, 1e-12 * std::abs(want));
        // The recovered scene passes the whole check, controlDict's warnings at most.
        EXPECT_NO_THROW(checkCase(CaseReader(dir), r, {"the case files", true}));
      }
}

// A time step whose acoustic Courant number is outside the scene's range (a controlDict edited by
// hand, deltaT 100 times init's) gives the default courant, so that the scene is still found and
// the different step is the check's warning, as for a case with wctgvDict.
TEST(CaseScene, ACaseWithoutWctgvDictWithAStepOutsideTheCourantRangeGivesTheDefault) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  fs::remove(sceneDictPath(dir));
  const std::string dt = number(100 * s.scales.toTime(foam::timeStep(s)));
  setEntry(dir + "/system/controlDict", "deltaT", dt);
  const Scene r = sceneFromCaseFiles(CaseReader(dir));
  EXPECT_EQ(r.courant, Scene{}.courant);
  EXPECT_NEAR(r.scales.mach, s.scales.mach, 1e-12 * s.scales.mach);
  const auto warnings = checkCase(CaseReader(dir), r, {"the case files", true});
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("entry 'deltaT': " + dt + ", but the scene (the case files) gives"),
            std::string::npos)
      << warnings[0];
}

TEST(CaseScene, ACaseWithoutWctgvDictThatIsNoWcTgvIsAnError) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  const Scene s = small();
  writeCase(dir, s, false);
  fs::remove(sceneDictPath(dir));
  VolField U = initialFields(s)[0];
  U.values[7] *= 1.001;  // no scale of the vortex gives this
  writeVolField(dir + "/0", "0", U, s.format);
  expectError<InputError>([&] { sceneFromCaseFiles(CaseReader(dir)); },
                          dir +
                              "/0/U: the initial fields are not those of a WC-TGV scene with the "
                              "mesh and constant/ of this case (tried wc average, wc centre, "
                              "classic average, classic centre)");
  setEntry(dir + "/system/controlDict", "application", "icoFoam");
  expectError<InputError>([&] { sceneFromCaseFiles(CaseReader(dir)); },
                          dir +
                              "/system/controlDict: entry 'application': expected "
                              "sonicLiquidFoam or rhoPimpleFoam, got 'icoFoam'");
}

}  // namespace
}  // namespace wctgv::foam
