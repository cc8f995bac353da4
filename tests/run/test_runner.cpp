#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/centre_history.hpp"
#include "run/record.hpp"
#include "run/reference.hpp"
#include "run/runner.hpp"
#include "sph/solution.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::run {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

TEST(Runners, EachIsFoundByItsNameAndHasItsOwnResults) {
  EXPECT_EQ(runnerNames(), (std::vector<std::string>{"openfoam", "sph", "spectral", "external"}));
  std::set<std::string> dirs;
  for (const Runner* r : runners()) {
    EXPECT_EQ(&runner(r->name(), "--solver"), r);
    EXPECT_EQ(r->resultsDir("c"), "c/postProcessing/" + r->resultsName());
    dirs.insert(r->resultsDir("c"));
    dirs.insert(r->resultsDir("c", metrics::Against::Spectral));
  }
  // Measured against either solution, no two runners share a results directory.
  EXPECT_EQ(dirs.size(), 2 * runners().size());
  EXPECT_EQ(runner("openfoam", "x").resultsDir("c"), "c/postProcessing/wctgv");
  EXPECT_EQ(runner("sph", "x").resultsDir("c"), "c/postProcessing/wctgv-sph");
  EXPECT_EQ(runner("sph", "x").resultsDir("c", metrics::Against::Spectral),
            "c/postProcessing/wctgv-sph-spectral");
  Scene s;
  s.solver = FoamSolver::RhoPimpleFoam;
  EXPECT_EQ(runner("openfoam", "x").solverName(s), "rhoPimpleFoam");
  // The particle solver's results name its scheme.
  EXPECT_EQ(runner("sph", "x").solverName(s), "sph (eulerian)");
  s.sph = sphPreset(ParticleMotion::Lagrangian);
  EXPECT_EQ(runner("sph", "x").solverName(s), "sph (lagrangian)");
}

TEST(Runners, AnUnknownNameIsAUsageErrorListingTheKnownOnes) {
  expectError<UsageError>([] { runner("lbm", "--solver"); },
                          "--solver: expected openfoam, sph, spectral or external, got 'lbm'");
}

TEST(Runners, EachIgnoresTheOtherSolversKeys) {
  const Runner& of = runner("openfoam", "x");
  const Runner& sph = runner("sph", "x");
  EXPECT_FALSE(of.reads("sph.delta"));
  EXPECT_TRUE(of.reads("format"));
  EXPECT_TRUE(sph.reads("sph.delta"));
  for (const char* k : {"courant", "cellValue", "solver", "format"})
    EXPECT_FALSE(sph.reads(k)) << k;
  EXPECT_TRUE(sph.reads("mach"));
  // The external block is the external runner's alone, and it reads the physics.
  const Runner& ext = runner("external", "x");
  for (const Runner* r : {&of, &sph, &runner("spectral", "x")})
    EXPECT_FALSE(r->reads("external.command")) << r->name();
  EXPECT_TRUE(ext.reads("external.command"));
  EXPECT_TRUE(ext.reads("mach"));
  EXPECT_FALSE(ext.reads("sph.delta"));
  EXPECT_FALSE(ext.reads("format"));
  // Each runner reads its own settings and passes only those on.
  RunOptions o;
  o.settings = {{"threads", "2"}};
  EXPECT_EQ(of.slots(o), 1);
  EXPECT_EQ(of.flags(o), std::vector<std::string>{});
  // threads is the particle solver's and the external command's, and nobody else's.
  EXPECT_EQ(ext.slots(o), 2);
  EXPECT_EQ(ext.flags(o), (std::vector<std::string>{"--threads", "2"}));
  EXPECT_EQ(sph.slots(RunOptions{}), 1);  // default 0, OpenMP's: one slot
  EXPECT_EQ(sph.setting(RunOptions{}, "threads"), "0");
  o.settings = {
      {"threads", "2"}, {"processes", "4"}, {"engine", "reference"}, {"with-errors", "true"}};
  EXPECT_EQ(of.slots(o), 4);
  EXPECT_EQ(sph.slots(o), 2);
  EXPECT_EQ(of.flags(o), (std::vector<std::string>{"--processes", "4"}));
  EXPECT_EQ(sph.flags(o),
            (std::vector<std::string>{"--threads", "2", "--engine", "reference", "--with-errors"}));
  std::vector<std::string> names;
  for (const Setting& s : allSettings()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"processes", "threads", "engine", "with-errors"}));
  EXPECT_EQ(sph.setting(o, "engine"), "reference");
  EXPECT_EQ(sph.setting(RunOptions{}, "engine"), "vector");
  o.settings = {{"processes", "0"}, {"engine", "fast"}, {"with-errors", "yes"}};
  expectError<UsageError>([&] { of.slots(o); },
                          "--processes: expected a positive whole number, got '0'");
  expectError<UsageError>([&] { sph.setting(o, "engine"); },
                          "--engine: expected vector or reference, got 'fast'");
  expectError<UsageError>([&] { sph.setting(o, "with-errors"); },
                          "--with-errors: expected true or false, got 'yes'");
  const Runner& spectral = runner("spectral", "x");
  for (const char* k : {"courant", "solver", "format", "sph.delta"})
    EXPECT_FALSE(spectral.reads(k)) << k;
  for (const char* k : {"mach", "reynolds", "cells", "cellValue", "endTime"})
    EXPECT_TRUE(spectral.reads(k)) << k;
  EXPECT_EQ(spectral.slots(o), 1);
}

// A 16^2 case to t = 0.02, written every 0.01 (or as given).
std::string smallCase(const TempDir& tmp, double endTime = 0.02, double writeInterval = 0.01) {
  Scene s;
  s.cells = 16;
  s.endTime = endTime;
  s.writeInterval = writeInterval;
  const std::string c = tmp / "c";
  foam::writeCase(c, s, false);
  return c;
}

TEST(SphRunner, MeasuresWhatItWroteAsItMeasuredItWhileRunning) {
  TempDir tmp;
  const std::string c = smallCase(tmp);
  const Runner& sph = runner("sph", "x");
  std::ostringstream log;
  Quiet quiet;
  RunOptions o;
  o.settings["threads"] = "1";
  const RunResult r = runCase(sph, c, o, quiet, log);
  ASSERT_TRUE(r.record.ok) << r.record.message;
  ASSERT_EQ(r.times.size(), 3u);
  EXPECT_TRUE(readRunRecord(sph.resultsDir(c)).has_value());
  const metrics::ErrorTable during = metrics::readErrorTable(sph.resultsDir(c) + "/errors.csv");
  const Measured m = sph.measure(c, MeasureOptions{}, log);
  EXPECT_EQ(m.failures, 0);
  ASSERT_EQ(m.times.size(), r.times.size());
  for (std::size_t i = 0; i < m.times.size(); ++i) {
    EXPECT_EQ(m.times[i].timeName, r.times[i].timeName);
    EXPECT_NEAR(m.times[i].U.l2, r.times[i].U.l2, 1e-12 * (1 + r.times[i].U.l2));
    EXPECT_NEAR(m.times[i].pCentreRelError, r.times[i].pCentreRelError, 1e-9);
  }
  // errors.csv written again from the files: every value of every row as the run wrote it.
  const metrics::ErrorTable after = metrics::readErrorTable(sph.resultsDir(c) + "/errors.csv");
  ASSERT_EQ(after.columns, during.columns);
  ASSERT_EQ(after.rows.size(), r.times.size());
  for (std::size_t i = 0; i < after.rows.size(); ++i)
    for (std::size_t k = 0; k < after.columns.size(); ++k) {
      const double a = during.rows[i][k], b = after.rows[i][k];
      if (std::isnan(a)) {
        EXPECT_TRUE(std::isnan(b)) << after.columns[k] << " row " << i;
      } else {
        EXPECT_NEAR(b, a, 1e-9 * (1 + std::abs(a))) << after.columns[k] << " row " << i;
      }
    }
}

TEST(SphRunner, MeasuredAgainstTheSpectralReferenceItWritesBesideTheAnalyticResults) {
  TempDir tmp;
  const std::string c = smallCase(tmp);
  const Runner& sph = runner("sph", "x");
  std::ostringstream log;
  Quiet quiet;
  RunOptions o;
  o.settings["threads"] = "1";
  const RunResult analytic = runCase(sph, c, o, quiet, log);
  o.against = metrics::Against::Spectral;
  const RunResult spectral = runCase(sph, c, o, quiet, log);
  ASSERT_TRUE(spectral.record.ok) << spectral.record.message;
  EXPECT_TRUE(readRunRecord(sph.resultsDir(c, o.against)).has_value());
  EXPECT_NE(
      readFile(sph.resultsDir(c, o.against) + "/summary.json").find("\"against\": \"spectral\""),
      std::string::npos);
  ASSERT_EQ(spectral.times.size(), 3u);
  // The same initial state: the same errors at t = 0; then the two solutions part by the analytic
  // solution's model error (Mach 0.1, Re 100), which is small against the particles' own error.
  EXPECT_NEAR(spectral.times[0].U.l2, analytic.times[0].U.l2, 1e-13);
  const double a = analytic.times[2].U.l2, b = spectral.times[2].U.l2;
  EXPECT_NE(a, b);
  EXPECT_NEAR(a, b, 0.05 * a);
  // Measuring the files again reuses the cached reference.
  MeasureOptions mo;
  mo.against = metrics::Against::Spectral;
  std::ostringstream again;
  const Measured m = sph.measure(c, mo, again);
  EXPECT_NE(again.str().find("reused"), std::string::npos) << again.str();
  EXPECT_NEAR(m.times[2].U.l2, b, 1e-12);
}

TEST(SpectralRunner, ItsErrorsAgainstTheAnalyticSolutionAreTheModelError) {
  TempDir tmp;
  const std::string c = smallCase(tmp, 0.2, 0.2);
  std::ostringstream log;
  Quiet quiet;
  const RunResult r = runCase(runner("spectral", "x"), c, RunOptions{}, quiet, log);
  ASSERT_TRUE(r.record.ok);
  ASSERT_EQ(r.times.size(), 2u);
  // Mach 0.1, Re 100, t = 0.2: 3.5e-4 relative (docs/reference.md), on 16^2 cell averages.
  EXPECT_NEAR(r.times[1].U.l2Rel, 3.5e-4, 0.3e-4);
  EXPECT_LT(r.times[0].U.l2Rel, 1e-14);
}

// How many times a log says the spectral equations were solved (reference: spectral, ... RK4
// steps).
int solves(const std::string& log) {
  int n = 0;
  for (std::size_t at = log.find(" RK4 steps"); at != std::string::npos;
       at = log.find(" RK4 steps", at + 1))
    ++n;
  return n;
}

// At 64 cells the runner's own solution (no self-check) has the reference's 64 modes: the two are
// cached apart, so that a run measured against the reference solves each once, and clear(),
// which removes the runner's solution to time it again, keeps the reference.
TEST(SpectralRunner, AtTheReferencesModesItsSolutionAndTheReferenceAreCachedApart) {
  TempDir tmp;
  Scene s;
  s.cells = 64;
  s.endTime = 0.01;
  s.writeInterval = 0.01;
  const std::string c = tmp / "c";
  foam::writeCase(c, s, false);
  const Runner& spectral = runner("spectral", "x");
  RunOptions o;
  o.against = metrics::Against::Spectral;
  Quiet quiet;
  std::ostringstream first, second;
  ASSERT_TRUE(runCase(spectral, c, o, quiet, first).record.ok) << first.str();
  EXPECT_EQ(solves(first.str()), 2) << first.str();
  EXPECT_NE(first.str().find("self-check against"), std::string::npos) << first.str();
  spectral.clear(c);
  EXPECT_TRUE(fs::is_regular_file(referenceCachePath(c, s.solutionParameters())));
  ASSERT_TRUE(runCase(spectral, c, o, quiet, second).record.ok) << second.str();
  EXPECT_EQ(solves(second.str()), 1) << second.str();
  EXPECT_NE(second.str().find(referenceCachePath(c, s.solutionParameters()) + " reused"),
            std::string::npos)
      << second.str();
}

// The benchmark's headline with no discretisation error: at Mach 0.1, inviscid, the classic
// start's centre-pressure noise is O(Ma) (1.04e-2 at t <= 1, docs/reference.md), the wc start's
// only the analytic solution's O(Ma^4) model error, even on 16^2 cells.
TEST(SpectralRunner, ItsCentrePressureNoiseIsTheInitialStatesAlone) {
  double noise[2];
  for (int classic = 0; classic < 2; ++classic) {
    TempDir tmp;
    Scene s;
    s.cells = 16;
    s.endTime = 0.5;
    s.writeInterval = 0.05;
    s.scales.reynolds = std::numeric_limits<double>::infinity();
    s.initialState =
        classic ? analytic::InitialState::Classic : analytic::InitialState::WeaklyCompressible;
    const std::string c = tmp / "c";
    foam::writeCase(c, s, false);
    std::ostringstream log;
    Quiet quiet;
    const RunResult r = runCase(runner("spectral", "x"), c, RunOptions{}, quiet, log);
    ASSERT_TRUE(r.record.ok) << r.record.message;
    noise[classic] = r.record.acousticNoise;
  }
  EXPECT_GT(noise[1], 3e-3);
  EXPECT_LT(noise[0], 2e-4);
}

// The history of every step, row by row the written times' measure: for SPH the same centre
// value and volume mean to the bit; its exact mean (the analytic 0) against the particles'
// volume-weighted mean of the exact field, which differs by the particles' quadrature error of
// p (O(0.25)) with weights m/rho: measured 1.1e-4 at t = 0.05 and 6.6e-6 at 0.1 on 16^2 with the
// default (Eulerian) particles, 6.4e-5 and 1.2e-4 with Lagrangian ones, so 3e-4 bounds it and a
// sign or scale slip (O(0.1)) is caught. The run record's noise is the history's, and measuring
// the written files again keeps the history.
TEST(SphRunner, RecordsTheCentrePressureAtEveryStep) {
  TempDir tmp;
  const std::string c = smallCase(tmp, 0.1, 0.05);
  const Runner& sph = runner("sph", "x");
  std::ostringstream log;
  Quiet quiet;
  RunOptions o;
  o.settings["threads"] = "1";
  const RunResult r = runCase(sph, c, o, quiet, log);
  ASSERT_TRUE(r.record.ok) << r.record.message;
  const auto h = metrics::readCentreCsv(sph.resultsDir(c) + "/centre.csv");
  const Scene s = foam::readScene(c);
  const metrics::AnalyticExact exact(sph::solutionParameters(s));
  EXPECT_EQ(h.size(), 17u);  // 16 steps of 0.00625 and t = 0
  for (const metrics::TimeErrors& t : r.times) {
    const auto row = std::find_if(h.begin(), h.end(),
                                  [&](const metrics::CentreRow& x) { return x.time == t.time; });
    ASSERT_NE(row, h.end()) << t.time;
    EXPECT_EQ(row->pCentre, t.pCentre);
    EXPECT_EQ(row->pMean, t.pMean);
    EXPECT_EQ(row->pCentreExact, t.pCentreExact);
    EXPECT_NEAR(t.pMeanExact, exact.meanPressure(t.time), 3e-4) << t.time;
  }
  EXPECT_DOUBLE_EQ(r.record.acousticNoise, metrics::historyNoise(s, exact, h));
  sph.measure(c, MeasureOptions{}, log);
  EXPECT_EQ(metrics::readCentreCsv(sph.resultsDir(c) + "/centre.csv").size(), h.size());
  EXPECT_NE(
      readFile(sph.resultsDir(c) + "/summary.json").find("\"acousticNoiseFrom\": \"history\""),
      std::string::npos);
}

// The spectral runner's own state at every step, its point value at the written times.
TEST(SpectralRunner, RecordsItsCentrePressureAtEveryStep) {
  TempDir tmp;
  const std::string c = smallCase(tmp, 0.02, 0.01);
  const Runner& spectral = runner("spectral", "x");
  std::ostringstream log;
  Quiet quiet;
  const RunResult r = runCase(spectral, c, RunOptions{}, quiet, log);
  ASSERT_TRUE(r.record.ok) << r.record.message;
  const auto h = metrics::readCentreCsv(spectral.resultsDir(c) + "/centre.csv");
  EXPECT_GT(h.size(), 10u);
  for (const metrics::TimeErrors& t : r.times) {
    const auto row = std::find_if(h.begin(), h.end(),
                                  [&](const metrics::CentreRow& x) { return x.time == t.time; });
    ASSERT_NE(row, h.end()) << t.time;
    EXPECT_NEAR(row->pCentre, t.pCentre, 1e-13);
    EXPECT_LT(std::abs(row->pMean), 1e-12);
  }
}

TEST(RunRecord, RoundTripsAndAMalformedOneNamesItsFile) {
  TempDir tmp;
  const std::string c = tmp / "case";
  const std::string results = runner("sph", "x").resultsDir(c);
  EXPECT_FALSE(readRunRecord(results).has_value());
  RunRecord r;
  r.ok = false;
  r.message = "sph: t = 0.5, step 12, particle 3: \"NaN\"";
  r.failedAt = 0.5;
  r.reachedTime = 0.4;
  r.wallSeconds = 1.25;
  r.cpuSeconds = 2.5;
  r.acousticNoise = 0.01;
  writeRunRecord(results, r);
  const auto back = readRunRecord(results);
  ASSERT_TRUE(back.has_value());
  EXPECT_FALSE(back->ok);
  EXPECT_EQ(back->message, "sph: t = 0.5, step 12, particle 3: 'NaN'");
  EXPECT_EQ(back->failedAt, 0.5);
  EXPECT_EQ(back->reachedTime, 0.4);
  EXPECT_EQ(back->wallSeconds, 1.25);
  EXPECT_EQ(back->cpuSeconds, 2.5);
  EXPECT_EQ(back->acousticNoise, 0.01);
  EXPECT_TRUE(std::isnan(back->acousticNoiseMeanFree));
  EXPECT_FALSE(readRunRecord(runner("openfoam", "x").resultsDir(c)).has_value());

  const std::string path = results + "/run";
  std::string text = readFile(path);
  text.replace(text.find("status          failed"), 22, "status          maybe");
  writeFileAtomic(path, text);
  expectError<InputError>([&] { readRunRecord(results); },
                          path + ":15: entry 'status': expected ok or failed, got 'maybe'");
}

}  // namespace
}  // namespace wctgv::run
