#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "study/builtin.hpp"
#include "study/spec.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::study {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

const char* spec = R"(name    s;
scene   { mach 0.2; endTime 0.5; writeInterval 0.25; sph { shifting true; } }
vary
{
    cells           (16 32);
    courant         (0.2 0.4);
    sph.diffusion   (molteniColagrossi antuono);
}
figures (ke convergence);
)";

TEST(Spec, ExpandsEveryCombinationAndRunsEachSolverOnlyOncePerDistinctScene) {
  const Spec s = parseSpec(spec, "s.dict");
  EXPECT_EQ(s.name, "s");
  ASSERT_EQ(s.vary.size(), 3u);
  const auto cases = expand(s);
  // 8 combinations; courant 0.4 with antuono is run by neither solver (SPH ignores courant,
  // OpenFOAM the sph block), so it is left out.
  ASSERT_EQ(cases.size(), 6u);
  int openfoam = 0, sph = 0;
  for (const auto& c : cases) {
    openfoam += c.runs("openfoam");
    sph += c.runs("sph");
    EXPECT_DOUBLE_EQ(c.scene.scales.mach, 0.2);
    EXPECT_TRUE(c.scene.sph.shifting);
  }
  EXPECT_EQ(openfoam, 4);  // cells x courant
  EXPECT_EQ(sph, 4);       // cells x diffusion
  EXPECT_EQ(cases[0].name, "cells-16_courant-0.2_sph.diffusion-molteniColagrossi");
  EXPECT_TRUE(cases[0].runs("openfoam") && cases[0].runs("sph"));
  EXPECT_EQ(cases[1].name, "cells-16_courant-0.2_sph.diffusion-antuono");
  EXPECT_TRUE(!cases[1].runs("openfoam") && cases[1].runs("sph"));
  EXPECT_EQ(cases[1].scene.sph.diffusion, DensityDiffusion::Antuono);
  EXPECT_EQ(cases[2].name, "cells-16_courant-0.4_sph.diffusion-molteniColagrossi");
  EXPECT_TRUE(cases[2].runs("openfoam") && !cases[2].runs("sph"));
  EXPECT_DOUBLE_EQ(cases[2].scene.courant, 0.4);
  EXPECT_EQ(cases.back().scene.cells, 32);
}

// `vary { sph.motion (...); }` runs each motion's preset, with the spec's own sph keys laid over
// both: not the Eulerian keys under Lagrangian motion.
TEST(Spec, VaryingTheMotionRunsEachPreset) {
  const Spec s = parseSpec(
      "scene { cells 16; sph { delta 0.05; } }\nvary { sph.motion (lagrangian eulerian); }\n"
      "solvers (sph);\n",
      "m.dict");
  const auto cases = expand(s);
  ASSERT_EQ(cases.size(), 2u);
  const SphParams& l = cases[0].scene.sph;
  EXPECT_EQ(l.motion, ParticleMotion::Lagrangian);
  EXPECT_EQ(l.filter, sphPreset(ParticleMotion::Lagrangian).filter);
  EXPECT_FALSE(l.deconvolveAdvection);
  EXPECT_EQ(l.delta, 0.05) << "the spec's own key";
  const SphParams& e = cases[1].scene.sph;
  EXPECT_EQ(e.motion, ParticleMotion::Eulerian);
  EXPECT_EQ(e.filter, SphParams{}.filter);
  EXPECT_TRUE(e.deconvolveAdvection);
  EXPECT_EQ(e.delta, 0.05);
  // A spec that sets an Eulerian-only key under Lagrangian motion is refused at its line.
  expectError<InputError>(
      [] {
        parseSpec("scene\n{\n    sph\n    {\n        motion lagrangian;\n"
                  "        deconvolveAdvection true;\n    }\n}\n",
                  "bad.dict");
      },
      "bad.dict:6: entry 'deconvolveAdvection': sph.deconvolveAdvection means nothing for motion "
      "lagrangian");
}

TEST(Spec, WithoutVaryIsOneCaseOfTheDefaults) {
  const auto cases = expand(parseSpec("solvers (sph);", "one.dict"));
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].name, "base");
  EXPECT_FALSE(cases[0].runs("openfoam"));
  EXPECT_TRUE(cases[0].runs("sph"));
  EXPECT_EQ(cases[0].scene.cells, Scene{}.cells);
}

TEST(Spec, MistakesFailAtTheirLine) {
  expectError<InputError>([] { parseSpec("name x;\nscene { mahc 0.1; }\n", "f.dict"); },
                          "f.dict:2: entry 'mahc': unknown entry; expected one of: FoamFile");
  expectError<InputError>([] { parseSpec("scene { mach 2; }", "f.dict"); },
                          "f.dict:1: entry 'mach': mach: expected a value in (0, 1), got 2");
  expectError<InputError>([] { parseSpec("\nvary { cels (8 16); }", "f.dict"); },
                          "f.dict:2: entry 'cels': unknown scene key; expected one of: length");
  expectError<InputError>([] { parseSpec("vary { sph.delt (0 1); }", "f.dict"); },
                          "entry 'sph.delt': unknown scene key");
  expectError<InputError>([] { parseSpec("vary { cells 8; }", "f.dict"); },
                          "f.dict:1: entry 'cells': expected a list ( ... )");
  expectError<InputError>([] { parseSpec("vary { cells (); }", "f.dict"); },
                          "entry 'cells': expected at least one value in ( )");
  expectError<InputError>(
      [] { parseSpec("solvers (openfoam lbm);", "f.dict"); },
      "f.dict:1: entry 'solvers': expected openfoam, sph, spectral and/or external, got 'lbm'");
  expectError<InputError>([] { parseSpec("figures (ke pie);", "f.dict"); },
                          "entry 'figures': unknown figure 'pie'; expected one of: ke, ");
  expectError<InputError>(
      [] { parseSpec("name x;\nsettings { processes 2; procs 4; }", "f.dict"); },
      "f.dict:2: entry 'procs': unknown entry; expected one of: processes, threads, engine, "
      "with-errors");
  expectError<InputError>([] { parseSpec("settings\n{\n processes 0;\n}", "f.dict"); },
                          "f.dict:3: entry 'processes': expected a positive whole number, got '0'");
  expectError<InputError>([] { parseSpec("settings { engine fast; }", "f.dict"); },
                          "f.dict:1: entry 'engine': expected vector or reference, got 'fast'");
  expectError<InputError>([] { parseSpec("settings { threads (1 2); }", "f.dict"); },
                          "f.dict:1: entry 'threads': expected a single word, got '( 1 2 )'");
  expectError<InputError>([] { parseSpec("processes 2;", "f.dict"); },
                          "f.dict:1: entry 'processes': unknown entry; expected one of: ");
  expectError<InputError>(
      [] { parseSpec("study x;", "f.dict"); },
      "f.dict:1: entry 'study': unknown entry; expected one of: FoamFile, name");
  // A value that is bad only in one combination names its vary line.
  expectError<InputError>([] { expand(parseSpec("vary\n{\n cells (16 2);\n}", "f.dict")); },
                          "f.dict:3: entry 'cells': cells: expected N in [4, 65536], got 2");
  expectError<UsageError>([] { loadSpec("/nonexistent/spec"); },
                          "/nonexistent/spec: no such spec file or built-in study; built-in: ");
}

TEST(Spec, SettingsAreTheRunnersOwnByName) {
  const Spec s = parseSpec("settings { processes 2; threads 3; with-errors true; }", "f.dict");
  EXPECT_EQ(s.settings, (std::map<std::string, std::string>{
                            {"processes", "2"}, {"threads", "3"}, {"with-errors", "true"}}));
  EXPECT_TRUE(parseSpec("name x;", "f.dict").settings.empty());
}

TEST(Spec, AgainstNamesTheSolutionEveryRunIsMeasuredAgainst) {
  EXPECT_EQ(parseSpec("solvers (sph);", "f.dict").against, metrics::Against::Analytic);
  const Spec s = parseSpec("solvers (sph);\nagainst spectral;", "f.dict");
  EXPECT_EQ(s.against, metrics::Against::Spectral);
  for (const Case& c : expand(s)) EXPECT_EQ(c.against, metrics::Against::Spectral);
  expectError<InputError>([] { parseSpec("against exact;", "f.dict"); },
                          "f.dict:1: entry 'against': against: expected analytic or spectral, got "
                          "'exact'");
}

TEST(Spec, TheExternalSolverRunsWhereTheSceneGivesItsCommand) {
  // Without `solvers`: every solver the scene configures; external only with a command.
  EXPECT_EQ(parseSpec("name a;", "a.dict").solvers,
            (std::vector<std::string>{"openfoam", "sph", "spectral"}));
  EXPECT_EQ(parseSpec("name b;\nscene { external { command \"true\"; } }\n", "b.dict").solvers,
            (std::vector<std::string>{"openfoam", "sph", "spectral", "external"}));
  expectError<InputError>([] { parseSpec("name c;\nsolvers (sph external);\n", "c.dict"); },
                          "c.dict:2: entry 'solvers': external: external.command: empty: set it "
                          "to the command that runs your code");
}

TEST(Spec, EveryBuiltInParsesAndExpands) {
  std::set<std::string> names(builtinNames().begin(), builtinNames().end());
  for (const char* n :
       {"default", "convergence", "mach", "model-error", "reynolds", "work-precision", "stability",
        "sph-schemes"})
    EXPECT_EQ(names.count(n), 1u) << n;
  for (const auto& n : builtinNames()) {
    const Spec s = loadSpec(n);
    EXPECT_EQ(s.name, n);
    EXPECT_FALSE(s.figures.empty()) << n;
    EXPECT_FALSE(expand(s).empty()) << n;
  }
  // The headline study runs both initial states at every Mach and Reynolds number, the SPH with
  // both schemes: 24 cases, OpenFOAM's and the spectral runs in the 12 of the first scheme.
  const auto mach = expand(loadSpec("mach"));
  EXPECT_EQ(mach.size(), 24u);
  int openfoam = 0;
  for (const auto& c : mach) openfoam += c.runs("openfoam");
  EXPECT_EQ(openfoam, 12);
}

}  // namespace
}  // namespace wctgv::study
