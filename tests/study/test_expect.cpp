#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/json.hpp"
#include "study/builtin.hpp"
#include "study/expect.hpp"
#include "study/spec.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::study {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

const std::string kStudy = R"(name    s;
scene   { mach 0.1; reynolds inf; endTime 1; writeInterval 0.5; }
vary    { cells (32 64); initialState (classic wc); }
solvers (openfoam sph);
)";

// The issue's block, verbatim.
const std::string kExpect = R"(expect
{
    headline64 { measure noiseRatio; solver sonicLiquidFoam; cells 64; max 0.3; }
    sphOrder   { measure order; norm U_L2; solver sph; initialState wc; min 1.8; }
    energy     { measure keChange; solver sph; maxAbs 0.01; }
    accuracy   { measure error; norm U_L2rel; solver openfoam; cells 64; max 1e-3; }
}
)";

TEST(Expect, TheIssuesBlockReadsAsWritten) {
  const Spec s = parseSpec(kStudy + kExpect, "s.dict");
  ASSERT_EQ(s.expect.size(), 4u);
  const Expectation& h = s.expect[0];
  EXPECT_EQ(h.name, "headline64");
  EXPECT_EQ(h.line, 7);
  EXPECT_EQ(h.measure, Measure::NoiseRatio);
  ASSERT_EQ(h.where.size(), 2u);
  EXPECT_EQ(h.where[0].key, "solver");
  EXPECT_EQ(h.where[0].value, "sonicLiquidFoam");
  EXPECT_EQ(h.where[1].key, "cells");
  EXPECT_EQ(h.where[1].value, "64");
  EXPECT_EQ(h.max, 0.3);
  EXPECT_FALSE(h.min || h.maxAbs);
  EXPECT_EQ(s.expect[1].norm, "U_L2");
  EXPECT_EQ(s.expect[1].min, 1.8);
  EXPECT_EQ(s.expect[1].where[1].value, "wc");
  EXPECT_EQ(s.expect[2].maxAbs, 0.01);
  EXPECT_EQ(s.expect[3].boundText(), "max 0.001");
  EXPECT_TRUE(s.expect[3].meets(1e-3));
  EXPECT_FALSE(s.expect[3].meets(1.1e-3));
  EXPECT_FALSE(s.expect[3].meets(std::nan("")));
}

TEST(Expect, SelectorValuesAreKeptAsTheResultsWriteThem) {
  const Spec s = parseSpec(kStudy +
                               "expect { a { measure error; norm U_L2; cells 64.0; "
                               "reynolds inf; sph.motion lagrangian; max 1; } }",
                           "s.dict");
  ASSERT_EQ(s.expect[0].where.size(), 3u);
  EXPECT_EQ(s.expect[0].where[0].value, "64");
  EXPECT_EQ(s.expect[0].where[1].value, "inf");
  EXPECT_EQ(s.expect[0].where[2].key, "sph.motion");
  EXPECT_EQ(s.expect[0].where[2].value, "lagrangian");
}

TEST(Expect, AnythingUnknownIsRefusedAtItsLine) {
  auto bad = [](const std::string& entry) {
    return [entry] { parseSpec(kStudy + "expect\n{\n    " + entry + "\n}\n", "s.dict"); };
  };
  expectError<InputError>(bad("a { measure noise; max 1; }"),
                          "s.dict:7: entry 'measure': unknown measure 'noise'; expected one of: "
                          "noiseRatio, order, keChange, error, accurateRuns");
  expectError<InputError>(bad("a { measure order; norm U_L3; min 1; }"),
                          "s.dict:7: entry 'norm': unknown norm 'U_L3' for measure order");
  expectError<InputError>(bad("a { measure error; norm U_L2; mach 0.1; colour red; max 1; }"),
                          "s.dict:7: entry 'colour': unknown key; expected measure, norm, min, "
                          "max, maxAbs, solver or a scene key");
  expectError<InputError>(bad("a { measure error; norm U_L2; below 1; }"),
                          "s.dict:7: entry 'below': unknown key");
  expectError<InputError>(bad("a { measure error; norm U_L2; }"),
                          "s.dict:7: entry 'a': expected a bound: min, max and/or maxAbs");
  expectError<InputError>(bad("a { measure error; max 1; }"),
                          "s.dict:7: entry 'a': measure error needs a norm");
  expectError<InputError>(bad("a { measure keChange; norm U_L2; max 1; }"),
                          "s.dict:7: entry 'norm': measure keChange takes no norm");
  expectError<InputError>(bad("a { measure keChange; solver fluent; max 1; }"),
                          "s.dict:7: entry 'solver': no run of the study has solver 'fluent'");
  expectError<InputError>(bad("a { measure keChange; cells many; max 1; }"), "s.dict:7");
  expectError<InputError>(bad("a { measure keChange; min 2; max 1; }"),
                          "s.dict:7: entry 'min': min 2 is above max 1");
  expectError<InputError>(bad("a { measure order; norm U_L2; cells 64; min 1; }"),
                          "s.dict:7: entry 'cells': an order is measured across cells");
  expectError<InputError>(bad("a { measure noiseRatio; initialState wc; max 1; }"),
                          "s.dict:7: entry 'initialState': a noise ratio is of the wc start");
  expectError<InputError>(bad("a 1;"), "s.dict:7: entry 'a': expected an expectation NAME {");
}

// A finished study's files as `wctgv study` writes them, with the numbers each check needs:
// noise, ke at t = 1 (from 0.25), U_L2rel at t = 1, per (solver, cells, initial state).
struct Study {
  TempDir tmp;
  std::string dir = tmp / "s";
  explicit Study(const std::string& sphName = "sph (eulerian)") {
    fs::create_directories(dir);
    writeFileAtomic(dir + "/study.dict", kStudy);
    json::Json runs = json::Json::array();
    std::string csv = "case,solver,status,cells,time,ke,ke_exact,U_L2rel\n";
    struct Plan {
      std::string solver;
      int cells;
      std::string init;
      double noise, ke, u;
      std::string status;
    };
    const std::vector<Plan> plan = {{"sonicLiquidFoam", 32, "classic", 0.02, 0.2495, 4e-3, "ok"},
                                    {"sonicLiquidFoam", 32, "wc", 0.01, 0.2496, 2e-3, "ok"},
                                    {"sonicLiquidFoam", 64, "classic", 0.02, 0.2499, 1e-3, "ok"},
                                    {"sonicLiquidFoam", 64, "wc", 0.002, 0.2499, 5e-4, "ok"},
                                    {sphName, 32, "classic", 0.03, 0.2490, 1e-2, "ok"},
                                    {sphName, 32, "wc", 0.015, 0.2200, 5e-3, "ok"},
                                    {sphName, 64, "classic", 0.03, 0.2498, 4e-3, "ok"},
                                    {sphName, 64, "wc", 0.003, 0.2499, 1e-3, "failed"}};
    for (const Plan& p : plan) {
      const std::string c = "cells-" + std::to_string(p.cells) + "_initialState-" + p.init;
      runs.push_back({{"case", c},
                      {"solver", p.solver},
                      {"status", p.status},
                      {"acousticNoise", p.noise},
                      {"params",
                       {{"mach", 0.1},
                        {"reynolds", nullptr},
                        {"cells", p.cells},
                        {"initialState", p.init},
                        {"sph.motion", "eulerian"}}},
                      {"latest", {{"U_L2rel", p.u}, {"U_L2", p.u / 2}}},
                      {"errorsCsv", "cases/" + c + "/postProcessing/x/errors.csv"}});
      for (double t : {0.0, 1.0})
        csv += c + "," + p.solver + "," + p.status + "," + std::to_string(p.cells) + "," +
               shortestText(t) + "," + shortestText(t == 0 ? 0.25 : p.ke) + ",0.25," +
               shortestText(t == 0 ? 0 : p.u) + "\n";
    }
    const json::Json orders = json::Json::array({{{"solver", sphName},
                                                  {"fixed", {{"initialState", "wc"}}},
                                                  {"norm", "U_L2"},
                                                  {"order", 1.9},
                                                  {"cells", {32, 64}}},
                                                 {{"solver", "sonicLiquidFoam"},
                                                  {"fixed", {{"initialState", "wc"}}},
                                                  {"norm", "U_L2"},
                                                  {"order", 2.1},
                                                  {"cells", {32, 64}}}});
    writeFileAtomic(dir + "/summary.json",
                    json::dump({{"study", "s"}, {"runs", runs}, {"orders", orders}}));
    writeFileAtomic(dir + "/results.csv", csv);
  }
  std::vector<CheckResult> check(const std::string& block) const {
    const Spec spec = parseSpec(kStudy + "expect {" + block + "}", "s.dict");
    return checkExpectations(dir, spec, spec.expect);
  }
};

TEST(Expect, ATightBoundFailsALooseOnePassesAndNoMatchFails) {
  const Study s;
  const auto r = s.check(
      "tight { measure noiseRatio; solver sonicLiquidFoam; cells 64; max 0.05; }"
      "loose { measure noiseRatio; solver sonicLiquidFoam; cells 64; max 0.2; }"
      "none  { measure error; norm U_L2; solver openfoam; mach 0.2; max 1; }");
  ASSERT_EQ(r.size(), 3u);
  ASSERT_EQ(r[0].groups.size(), 1u);
  EXPECT_NEAR(r[0].groups[0].value, 0.1, 1e-12);  // 0.002 / 0.02
  EXPECT_FALSE(r[0].passed);
  EXPECT_EQ(r[0].message,
            "noiseRatio = 0.1 [sonicLiquidFoam cells-64_initialState-wc, sonicLiquidFoam "
            "cells-64_initialState-classic]; expected max 0.05 (1 of 1 outside)");
  EXPECT_TRUE(r[1].passed);
  EXPECT_FALSE(r[2].passed);
  EXPECT_TRUE(r[2].groups.empty());
  EXPECT_EQ(r[2].message, "error U_L2: matched no run (solver openfoam, mach 0.2); expected max 1");
}

TEST(Expect, TheRunnerNamePicksEveryScheme) {
  const Study s;  // the SPH's runs named "sph (eulerian)"
  const auto r = s.check(
      "order  { measure order; norm U_L2; solver sph; initialState wc; min 1.8; }"
      "energy { measure keChange; solver sph; maxAbs 0.01; }"
      "scheme { measure keChange; solver \"sph (eulerian)\"; cells 64; maxAbs 0.01; }"
      "motion { measure keChange; sph.motion lagrangian; maxAbs 1; }"
      "ofU    { measure error; norm U_L2rel; solver openfoam; cells 64; max 1e-3; }");
  ASSERT_EQ(r[0].groups.size(), 1u);
  EXPECT_DOUBLE_EQ(r[0].groups[0].value, 1.9);
  EXPECT_EQ(r[0].groups[0].runs.size(), 1u);  // the 64^2 wc run failed: only 32^2 is ok
  EXPECT_TRUE(r[0].passed);
  // Four SPH runs: one lost 12% (0.22 from 0.25), one failed (not measured).
  ASSERT_EQ(r[1].groups.size(), 4u);
  EXPECT_NEAR(r[1].groups[1].value, -0.12, 1e-12);
  EXPECT_TRUE(std::isnan(r[1].groups[3].value));
  EXPECT_EQ(r[1].groups[3].note, "status failed");
  EXPECT_FALSE(r[1].passed);
  EXPECT_EQ(r[2].groups.size(), 2u);
  EXPECT_FALSE(r[3].passed);  // no lagrangian run: matched nothing
  ASSERT_EQ(r[4].groups.size(), 2u);
  EXPECT_TRUE(r[4].passed);
}

TEST(Expect, AccurateRunsIsTheStabilityMapsCountPerSolver) {
  const Study s("sph");
  const auto r = s.check("stable { measure accurateRuns; min 1; }");
  ASSERT_EQ(r[0].groups.size(), 2u);
  EXPECT_EQ(r[0].groups[0].solver, "sonicLiquidFoam");
  EXPECT_DOUBLE_EQ(r[0].groups[0].value, 1.0);
  EXPECT_TRUE(r[0].groups[0].passed);
  // sph: one degraded (ke -12% > 10%), one blown up, two accurate.
  EXPECT_DOUBLE_EQ(r[0].groups[1].value, 0.5);
  EXPECT_EQ(r[0].groups[1].note, "2 of 4 accurate");
  EXPECT_FALSE(r[0].passed);
}

TEST(Expect, JunitHasATestcasePerExpectationAndAFailureWithTheMessage) {
  const Study s;
  const auto r = s.check(
      "tight { measure noiseRatio; cells 64; max 0.05; }"
      "loose { measure keChange; solver sonicLiquidFoam; maxAbs 0.01; }");
  const std::string x = junitXml("s", r);
  EXPECT_NE(x.find("<testsuite name=\"s\" tests=\"2\" failures=\"1\""), std::string::npos) << x;
  EXPECT_NE(x.find("<testcase name=\"tight\" classname=\"wctgv.s\" file=\"s.dict\" line=\"5\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<failure type=\"CheckFailed\" message=\"noiseRatio = 0.1 [sonicLiquidFoam "
                   "cells-64_initialState-wc, sonicLiquidFoam cells-64_initialState-classic]; "
                   "not measured (a run of the pair is not ok) [sph (eulerian) "
                   "cells-64_initialState-wc, sph (eulerian) cells-64_initialState-classic]; "
                   "expected max 0.05 (2 of 2 outside)\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<testcase name=\"loose\""), std::string::npos);
  EXPECT_EQ(x.find("<failure", x.find("<testcase name=\"loose\"")), std::string::npos);
  const auto j = json::Json::parse(checksJson(r));
  EXPECT_EQ(j["checks"][1]["passed"], true);
  EXPECT_EQ(j["checks"][0]["groups"][1]["value"], nullptr);
}

TEST(Expect, AMalformedStudyIsAnInputErrorNamingItsFile) {
  const Study s;
  writeFileAtomic(s.dir + "/summary.json", "{\"runs\": [{\"case\": \"a\", \"solver\": \"sph\"}]}");
  expectError<InputError>([&] { s.check("e { measure keChange; maxAbs 1; }"); },
                          s.dir +
                              "/summary.json: runs[0]: expected strings \"case\", \"solver\" "
                              "and \"status\"");
  writeFileAtomic(s.dir + "/summary.json", "{\"runs\": [");
  expectError<InputError>([&] { s.check("e { measure keChange; maxAbs 1; }"); },
                          s.dir + "/summary.json: expected valid JSON");
}

TEST(Expect, AFileOfItsOwnHoldsOnlyAnExpectBlock) {
  TempDir tmp;
  const Spec spec = parseSpec(kStudy, "s.dict");
  writeFileAtomic(tmp / "e.dict", kExpect);
  EXPECT_EQ(readExpectFile(tmp / "e.dict", spec).size(), 4u);
  writeFileAtomic(tmp / "f.dict", kExpect + "figures (ke);\n");
  expectError<InputError>(
      [&] { readExpectFile(tmp / "f.dict", spec); },
      tmp / "f.dict" + ":8: entry 'figures': unknown entry; expected one of: FoamFile, expect");
  expectError<IoError>([&] { readExpectFile(tmp / "none", spec); }, "none: not found (--expect");
}

std::string usageMd() {
  std::ifstream in(std::string(WCTGV_DOCS_DIR) + "/usage.md");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Expect, TheDocsSpecExampleReads) {
  const std::string doc = usageMd();
  const auto from = doc.find("```\nname     mach;");
  ASSERT_NE(from, std::string::npos) << "docs/usage.md: the spec example";
  const auto to = doc.find("```", from + 4);
  const Spec s = parseSpec(doc.substr(from + 4, to - from - 4), "usage.md");
  ASSERT_EQ(s.expect.size(), 4u);
  EXPECT_EQ(s.expect[1].name, "sphOrder");
}

TEST(Expect, TheDefaultStudyCarriesTheBenchmarksExpectationsAsTheDocsQuote) {
  const Spec s = loadSpec("default");
  std::vector<std::string> names;
  for (const auto& e : s.expect) names.push_back(e.name + " " + e.boundText());
  EXPECT_EQ(names,
            (std::vector<std::string>{"headlineOpenfoam max 0.35", "headlineSph max 0.35",
                                      "wcOrder min 1.8", "energy maxAbs 0.01", "accurate min 1"}));
  const std::string doc = usageMd();
  for (const char* quoted : {"the SPH, bound 0.35", "3.00, bound 1.8", "0.73%, bound 1%",
                             "8 of 8 runs accurate, bound all"})
    EXPECT_NE(doc.find(quoted), std::string::npos) << "docs/usage.md: " << quoted;
}

}  // namespace
}  // namespace wctgv::study
