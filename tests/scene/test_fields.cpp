#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cli/init.hpp"
#include "core/error.hpp"
#include "foam/scene_dict.hpp"
#include "scene/scene.hpp"
#include "study/spec.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

TEST(Range, SaysWhatItAccepts) {
  EXPECT_EQ(Range::closed(0, 1).text(), "a value in [0, 1]");
  EXPECT_EQ(Range::leftOpen(0, 2).text(), "a value in (0, 2]");
  EXPECT_EQ(Range::open(0, 1).text(), "a value in (0, 1)");
  EXPECT_EQ(Range::atLeast(0).text(), "a finite value >= 0");
  EXPECT_EQ(Range::above(0).text(), "a finite value > 0");
  EXPECT_TRUE(Range::closed(0, 1).contains(1));
  EXPECT_FALSE(Range::open(0, 1).contains(1));
  EXPECT_FALSE(Range::above(0).contains(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(Range::closed(0, 1).contains(std::nan("")));
}

template <class S>
void expectUniqueDocumentedKeys(const std::vector<Field<S>>& table) {
  std::set<std::string> keys;
  for (const auto& f : table) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    EXPECT_FALSE(f.doc.empty()) << f.key;
  }
}

TEST(SceneFields, KeysAreUniqueAndEachHasADoc) {
  expectUniqueDocumentedKeys(sceneFields());
  expectUniqueDocumentedKeys(sphFields());
}

TEST(SceneFields, OneDefaultFromEveryEntryPoint) {
  // What `wctgv init` writes with its flags' defaults, and the scene of a study spec that sets
  // nothing, are Scene{} in every key.
  TempDir tmp;
  cli::InitOptions o;
  o.casePath = tmp / "c";
  std::ostringstream out, err;
  cli::runInit(o, out, err);
  const Scene init = foam::readScene(o.casePath);
  const Scene spec =
      study::expand(study::parseSpec("name s;\nsolvers (openfoam);\nfigures (ke);\n", "s.dict"))
          .at(0)
          .scene;
  for (const auto& f : sceneFields()) {
    EXPECT_EQ(f.text(init), defaultText(f.key)) << "wctgv init: " << f.key;
    EXPECT_EQ(f.text(spec), defaultText(f.key)) << "a study spec: " << f.key;
  }
  for (const auto& f : sphFields()) {
    EXPECT_EQ(f.text(init.sph), defaultText("sph." + f.key)) << "wctgv init: sph." << f.key;
    EXPECT_EQ(f.text(spec.sph), defaultText("sph." + f.key)) << "a study spec: sph." << f.key;
  }
  // The defaults the docs state.
  EXPECT_EQ(defaultText("reynolds"), "100");
  EXPECT_EQ(defaultText("initialState"), "wc");
  EXPECT_EQ(defaultText("sph.hOverDx"), "2.5");
  EXPECT_THROW(defaultText("nonsense"), std::logic_error);
}

// The external block's formats are checked from the particle formats' table, where the scene is
// read: the state one the toolkit writes as particles, the output one it reads.
TEST(ExternalFields, TheFormatsAreTheTablesWithTheKeyNamed) {
  ExternalParams p;
  p.validate();
  for (const char* state : {"csv", "vtp", "h5part"}) {
    p.state = state;
    p.validate();
  }
  p.state = "vti";  // written, but cells
  expectError<InvalidParameter>([&] { p.validate(); },
                                "external.state: expected csv, vtp or h5part, got 'vti'");
  p = ExternalParams{};
  for (const char* format : {"auto", "csv", "vtp", "vtu", "vtk", "pvd", "h5part", "pysph"}) {
    p.format = format;
    p.validate();
  }
  p.format = "npz";  // a name of the table, but not read
  try {
    p.validate();
    ADD_FAILURE() << "external.format npz accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.key(), "format");
    EXPECT_STREQ(
        e.what(),
        "external.format: expected auto, csv, vtp, vtu, vtk, pvd, h5part, pysph, got 'npz'");
  }
}

TEST(SphFields, RangesAreCheckedWithTheKeyNamed) {
  SphParams p;
  p.validate();
  p.hOverDx = 5;
  expectError<InvalidParameter>([&] { p.validate(); },
                                "sph.hOverDx: expected a value in [1, 4], got 5");
  p = SphParams{};
  p.shiftN = 0;
  expectError<InvalidParameter>([&] { p.validate(); },
                                "sph.shiftN: expected a finite value > 0, got 0");
  p = SphParams{};
  p.densityBand = 1;
  try {
    p.validate();
    ADD_FAILURE() << "densityBand 1 accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.key(), "densityBand");
  }
}

TEST(SceneFields, AChoiceRejectsAnUnknownWordNamingTheFlag) {
  Scene s;
  const auto* f = findField(sceneFields(), "solver");
  ASSERT_TRUE(f);
  f->setWord(s, "rhoPimpleFoam", "--solver");
  EXPECT_EQ(s.solver, FoamSolver::RhoPimpleFoam);
  expectError<UsageError>([&] { f->setWord(s, "icoFoam", "--solver"); },
                          "--solver: expected sonicLiquidFoam or rhoPimpleFoam, got 'icoFoam'");
  EXPECT_EQ(findField(sceneFields(), "sph"), nullptr);
}

}  // namespace
}  // namespace wctgv
