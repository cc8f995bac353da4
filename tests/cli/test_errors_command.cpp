#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "cli/errors.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_writer.hpp"
#include "foam/scene_dict.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::cli {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

// A case whose time 0.5 holds the initial fields again (a perfect "solver" for inviscid wc).
std::string makeCase(const TempDir& tmp, const std::string& name, int cells) {
  Scene s;
  s.cells = cells;
  s.scales.reynolds = std::numeric_limits<double>::infinity();
  const std::string dir = tmp / name;
  foam::writeCase(dir, s, false);
  std::filesystem::copy(dir + "/0", dir + "/0.5");
  return dir;
}

ErrorsOptions options(std::vector<std::string> cases) {
  ErrorsOptions o;
  o.cases = std::move(cases);
  return o;
}

TEST(ErrorsCommand, WritesCsvAndSummaryAndPrintsTheTable) {
  TempDir tmp;
  const std::string dir = makeCase(tmp, "c", 8);
  std::ostringstream out, err;
  runErrors(options({dir}), out, err);
  EXPECT_TRUE(err.str().empty()) << err.str();
  EXPECT_NE(out.str().find(": 2 times, 8x8, Ma 0.1"), std::string::npos) << out.str();
  const std::string csv = readFile(dir + "/postProcessing/wctgv/errors.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  // Inviscid wc is steady, so the copied initial state is exact at t = 0.5 too.
  EXPECT_NE(csv.find("\n0.5,0,0,0,0,0,0,"), std::string::npos) << csv;
  EXPECT_TRUE(std::filesystem::exists(dir + "/postProcessing/wctgv/summary.json"));
}

TEST(ErrorsCommand, ABadTimeIsReportedAndTheOthersStillMeasured) {
  TempDir tmp;
  const std::string dir = makeCase(tmp, "c", 8);
  std::filesystem::copy(dir + "/0", dir + "/0.25");
  const std::string p = readFile(dir + "/0.25/p");
  writeFileAtomic(dir + "/0.25/p", p.substr(0, p.size() / 2));  // truncated
  std::ostringstream out, err;
  // The bad time's own error is the one line reported, after the good times were written.
  try {
    runErrors(options({dir}), out, err);
    ADD_FAILURE() << "did not throw";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(dir + "/0.25/p:", 0), 0u) << m;
    EXPECT_NE(m.find("(truncated?)"), std::string::npos) << m;
    EXPECT_EQ(m.find("more time(s)"), std::string::npos) << m;
  }
  EXPECT_EQ(err.str(), "");
  EXPECT_NE(out.str().find(": 2 times"), std::string::npos) << out.str();
}

TEST(ErrorsCommand, AllTimesFailingKeepsTheEarlierResults) {
  TempDir tmp;
  const std::string dir = makeCase(tmp, "c", 8);
  std::ostringstream out, err;
  runErrors(options({dir}), out, err);
  const std::string good = readFile(dir + "/postProcessing/wctgv/errors.csv");
  // Not 0/: the case check reads it before anything is measured.
  std::filesystem::copy(dir + "/0.5", dir + "/0.25");
  for (const char* t : {"0.25", "0.5"}) writeFileAtomic(dir + "/" + t + "/p", "garbage");
  ErrorsOptions o = options({dir});
  o.time = "0.25,0.5";
  expectError<Error>([&] { runErrors(o, out, err); }, "; 1 more time(s) could not be measured");
  EXPECT_EQ(readFile(dir + "/postProcessing/wctgv/errors.csv"), good);
}

// Each mode refuses, before anything is measured, the flags it would ignore: the flag, what it is
// for and the mode of the call in one line.
TEST(ErrorsCommand, EachModeRefusesTheFlagsOfTheOthers) {
  TempDir tmp;
  const std::string a = makeCase(tmp, "a", 8), b = makeCase(tmp, "b", 16);
  const std::string particles =
      "--particles (another code's files, against the scene of "
      "CASE/system/wctgvDict)";
  std::ostringstream out, err;
  ErrorsOptions o = options({a});
  o.allowCount = true;
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "--allow-count is for " + particles + ", not one OpenFOAM case");
  o = options({a, b});
  o.times = {0.5};
  expectError<UsageError>(
      [&] { runErrors(o, out, err); },
      "--times is for " + particles + ", not two or more OpenFOAM cases (their orders)");
  o = options({a});
  o.requireOrder = {"U_L2=1"};
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "--require-order is for two or more OpenFOAM cases (their orders), not "
                          "one OpenFOAM case");
  o = options({a});
  o.particles = a + "/p.csv";
  o.time = "latest";
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "--time is for OpenFOAM cases, not " + particles);
  o.time = "all";
  o.pRef = 2.0;  // a scene flag given by its value alone
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "--p-ref is for OpenFOAM cases, not " + particles);
  o.pRef = ErrorsOptions{}.pRef;
  o.allowMixed = true;
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "--allow-mixed is for OpenFOAM cases, not " + particles);
  EXPECT_TRUE(out.str().empty()) << out.str();
  EXPECT_FALSE(std::filesystem::exists(a + "/postProcessing"));
  EXPECT_FALSE(std::filesystem::exists(b + "/postProcessing"));
}

TEST(ErrorsCommand, SceneComesFromTheDictOrFromFlagsNeverBoth) {
  TempDir tmp;
  const std::string dir = makeCase(tmp, "c", 8);
  ErrorsOptions o = options({dir});
  o.mach = "0.2";
  std::ostringstream out, err;
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "system/wctgvDict holds the scene of this case; scene flags");
  runErrors(options({dir}), out, err);
  const std::string withDict = readFile(dir + "/postProcessing/wctgv/errors.csv");
  std::filesystem::remove(dir + "/system/wctgvDict");
  std::filesystem::remove_all(dir + "/postProcessing");
  out.str("");
  // Without flags the scene is the one the case files give, and the numbers are the same.
  runErrors(options({dir}), out, err);
  EXPECT_NE(out.str().find(dir + ": no system/wctgvDict: the scene is from the case files: "
                                 "sonicLiquidFoam, 8x8, L 1, U0 1, Ma 0.1, Re inf, wc state, "
                                 "cellValue average\n"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(readFile(dir + "/postProcessing/wctgv/errors.csv"), withDict);
  ErrorsOptions machOnly = options({dir});
  machOnly.mach = "0.1";
  expectError<UsageError>([&] { runErrors(machOnly, out, err); },
                          "no system/wctgvDict; scene flags need --mach and --reynolds");
  o.mach = "abc";
  o.reynolds = "inf";
  expectError<UsageError>([&] { runErrors(o, out, err); }, "--mach: expected a number, got 'abc'");
  o.mach = "0.1";
  o.cellValue = "average";
  runErrors(o, out, err);
  EXPECT_NE(readFile(dir + "/postProcessing/wctgv/errors.csv").find("\n0.5,0,0,0,"),
            std::string::npos);
}

TEST(ErrorsCommand, ConvergenceTableAndOrderCheck) {
  TempDir tmp;
  const std::string a = makeCase(tmp, "a", 8), b = makeCase(tmp, "b", 16);
  ErrorsOptions o = options({a, b});
  o.requireOrder = {"omega_L2=1.8"};
  std::ostringstream out, err;
  runErrors(o, out, err);
  EXPECT_NE(out.str().find("convergence at t = 0.5"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("check: order of omega_L2 "), std::string::npos) << out.str();
  // The order the check reports is the one the two cases' errors.csv give (the copies of the
  // initial state measured at t = 0.5: the cell averages' own error against the point values).
  auto omegaAtLatest = [](const std::string& dir) {
    std::istringstream csv(readFile(dir + "/postProcessing/wctgv/errors.csv"));
    std::string header, line, last;
    std::getline(csv, header);
    while (std::getline(csv, line))
      if (!line.empty()) last = line;
    std::istringstream h(header), v(last);
    std::string name, value;
    while (std::getline(h, name, ',') && std::getline(v, value, ','))
      if (name == "omega_L2") return std::stod(value);
    ADD_FAILURE() << "no omega_L2 in " << dir;
    return 0.0;
  };
  const double order = std::log2(omegaAtLatest(a) / omegaAtLatest(b));
  EXPECT_GT(order, 1.5) << "the cell averages' error converges";
  o.requireOrder = {"omega_L2=3"};
  expectError<CheckFailed>([&] { runErrors(o, out, err); },
                           "observed order of omega_L2 is " + fourDigits(order) +
                               ", required >= 3");
  o.requireOrder = {"bogus=1"};
  expectError<UsageError>([&] { runErrors(o, out, err); }, "--require-order: expected NORM=MIN");
  o.requireOrder = {};
  std::filesystem::rename(b + "/0.5", b + "/0.25");
  expectError<UsageError>([&] { runErrors(o, out, err); },
                          "convergence needs one time in every case");
}

TEST(ErrorsCommand, ConvergenceNeedsOneSceneUnlessAllowedMixed) {
  TempDir tmp;
  const std::string a = makeCase(tmp, "a", 8), b = makeCase(tmp, "b", 16);
  Scene other = foam::readScene(b);
  other.scales.reynolds = 50;
  other.solver = FoamSolver::RhoPimpleFoam;
  // A whole case of the other scene, so that only the scenes differ, not case and scene.
  foam::writeCase(b, other, true);
  std::filesystem::copy(b + "/0", b + "/0.5");
  std::ostringstream out, err;
  expectError<UsageError>(
      [&] {
        runErrors(options({a, b}), out, err);
      },
      "convergence needs one scene on several meshes: " + b + " differs from " + a +
          " in reynolds (inf vs 50), solver (sonicLiquidFoam vs rhoPimpleFoam); only cells may "
          "differ (--allow-mixed to compare them anyway)");
  // Refused before anything was measured.
  EXPECT_FALSE(std::filesystem::exists(a + "/postProcessing"));
  EXPECT_EQ(out.str(), "");
  ErrorsOptions o = options({a, b});
  o.allowMixed = true;
  runErrors(o, out, err);
  EXPECT_NE(out.str().find("convergence at t = 0.5"), std::string::npos) << out.str();
}

TEST(ErrorsCommand, ACaseTheSolverHasNotRunIsAnErrorNotNoise) {
  TempDir tmp;
  Scene s;
  s.cells = 8;
  const std::string dir = tmp / "c";
  foam::writeCase(dir, s, false);
  std::ostringstream out, err;
  for (const char* spec : {"all", "latest"}) {
    ErrorsOptions o = options({dir});
    o.time = spec;
    expectError<InputError>([&] { runErrors(o, out, err); },
                            dir +
                                ": no time after 0 is written: run the solver first (wctgv "
                                "run-case " +
                                dir + " --solver openfoam)");
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/postProcessing"));
  // Time 0 asked for by name is the initialisation's error, and no noise is made of it.
  ErrorsOptions o = options({dir});
  o.time = "0";
  runErrors(o, out, err);
  EXPECT_NE(out.str().find("acoustic noise n/a (needs two times after 0)"), std::string::npos)
      << out.str();
}

TEST(ErrorsCommand, ErrorsCsvKeepsEveryTimeMeasuredSoFar) {
  TempDir tmp;
  const std::string dir = makeCase(tmp, "c", 8);
  std::filesystem::copy(dir + "/0", dir + "/0.25");
  const std::string csv = dir + "/postProcessing/wctgv/errors.csv";
  std::ostringstream out, err;
  runErrors(options({dir}), out, err);
  const std::string all = readFile(csv);
  EXPECT_EQ(std::count(all.begin(), all.end(), '\n'), 4) << all;  // header, 0, 0.25, 0.5
  ErrorsOptions o = options({dir});
  o.time = "latest";
  out.str("");
  runErrors(o, out, err);
  // The same rows, byte for byte: the earlier times were measured again, not dropped.
  EXPECT_EQ(readFile(csv), all);
  EXPECT_NE(out.str().find("1 times, 8x8"), std::string::npos) << out.str();
  EXPECT_NE(out.str().find("(with 2 earlier time(s) measured again)"), std::string::npos)
      << out.str();
  // A time written anew replaces its row: the newest measurement wins.
  std::filesystem::remove_all(dir + "/0.5");
  std::filesystem::copy(dir + "/0", dir + "/0.5");
  Scene s = foam::readScene(dir);
  const auto fields = foam::initialFields(s);
  foam::VolField U = fields[0];
  for (double& v : U.values) v *= 1.5;
  foam::writeVolField(dir + "/0.5", "0.5", U, s.format);
  runErrors(o, out, err);
  const std::string merged = readFile(csv);
  EXPECT_EQ(std::count(merged.begin(), merged.end(), '\n'), 4) << merged;
  EXPECT_EQ(merged.find("\n0.5,0,0,0,"), std::string::npos) << merged;
  EXPECT_NE(merged.find("\n0.25,0,0,0,"), std::string::npos) << merged;
}

}  // namespace
}  // namespace wctgv::cli
