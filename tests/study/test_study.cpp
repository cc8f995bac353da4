// The study: cases reused by scene across specs, and the job pool's progress line.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "run/record.hpp"
#include "run/runner.hpp"
#include "study/spec.hpp"
#include "study/study.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::study {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

Spec specOf(const std::string& vary) {
  return parseSpec("name s;\nscene { mach 0.2; endTime 0.1; writeInterval 0.05; }\nvary { " + vary +
                       " }\nsolvers (openfoam);\nfigures (ke);\n",
                   "s.dict");
}

// A finished run in every case, as `wctgv run-case` leaves its record.
void finishAll(const std::vector<Case>& cases, const std::string& dir) {
  for (const Case& c : cases)
    run::writeRunRecord(run::runner("openfoam", "test").resultsDir(dir + "/cases/" + c.name), {});
}

std::vector<std::string> caseDirs(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(Study, AnotherSpecKeepsTheRunsOfEveryUnchangedScene) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  std::ostringstream out;
  const auto first = prepare(specOf("cells (8 16); courant (0.2 0.4);"), dir, {}, out);
  ASSERT_EQ(first.size(), 4u);
  finishAll(first, dir);
  writeFileAtomic(dir + "/cases/cells-8_courant-0.2/notes", "mine");
  // courant 0.4 dropped, cells 32 added: two scenes unchanged, named now by cells alone.
  const Spec second = specOf("cells (8 16 32);");
  const auto cases = prepare(second, dir, {}, out);
  EXPECT_NE(out.str().find(dir + ": another spec: 2 case(s) of an unchanged scene kept with their "
                                 "runs, 1 to make, 2 removed"),
            std::string::npos)
      << out.str();
  EXPECT_EQ(caseDirs(dir + "/cases"),
            (std::vector<std::string>{"cells-16", "cells-32", "cells-8"}));
  EXPECT_EQ(readFile(dir + "/cases/cells-8/notes"), "mine");  // the same directory, renamed
  const auto jobs = pendingJobs(second, cases, dir, {});
  ASSERT_EQ(jobs.size(), 1u);
  EXPECT_NE(jobs[0].casePath.find("/cases/cells-32"), std::string::npos) << jobs[0].casePath;
  EXPECT_EQ(readFile(dir + "/study.dict"), second.text);
  EXPECT_FALSE(fs::exists(dir + "/.previous"));
}

TEST(Study, KeepMovesTheDroppedCasesAsideAndForceStartsOver) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  std::ostringstream out;
  finishAll(prepare(specOf("cells (8 16);"), dir, {}, out), dir);
  StudyOptions keep;
  keep.keep = true;
  prepare(specOf("cells (16);"), dir, keep, out);
  EXPECT_EQ(caseDirs(dir + "/cases"), std::vector<std::string>{"cells-16"});
  EXPECT_EQ(caseDirs(dir + "/kept"), std::vector<std::string>{"cells-8"});
  EXPECT_TRUE(
      run::readRunRecord(run::runner("openfoam", "test").resultsDir(dir + "/kept/cells-8")));
  StudyOptions force;
  force.force = true;
  const Spec third = specOf("cells (16 8);");
  const auto cases = prepare(third, dir, force, out);
  EXPECT_FALSE(fs::exists(dir + "/kept"));
  EXPECT_EQ(pendingJobs(third, cases, dir, {}).size(), 2u);  // every run made again
  finishAll(cases, dir);
  EXPECT_EQ(pendingJobs(third, prepare(third, dir, {}, out), dir, {}).size(), 0u);  // resumes
  EXPECT_EQ(pendingJobs(third, prepare(third, dir, force, out), dir, {}).size(),
            2u);  // the same spec too
}

// The guard of `wctgv init`: a slip such as reynolds 0.001 plans millions of steps; the study
// refuses it as init does, before any case is written, and --allow-long lets it through.
// A spec's settings reach each job's runner (its run-case flags, its slots), over the study's
// own threads per run; a setting a runner does not have is not passed to it.
TEST(Study, TheSpecsSettingsReachEveryJobsRunner) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  std::ostringstream out;
  const Spec spec = parseSpec(
      "name s;\nscene { mach 0.2; endTime 0.1; writeInterval 0.05; }\nsolvers (openfoam sph);\n"
      "settings { processes 2; engine reference; }\n",
      "s.dict");
  StudyOptions o;
  o.sphThreads = 3;
  auto jobs = pendingJobs(spec, prepare(spec, dir, o, out), dir, o);
  ASSERT_EQ(jobs.size(), 2u);
  auto tail = [](const Job& j) {
    return std::vector<std::string>(j.argv.begin() + 5, j.argv.end());
  };
  EXPECT_EQ(jobs[0].runner->name(), "openfoam");
  EXPECT_EQ(tail(jobs[0]), (std::vector<std::string>{"--processes", "2"}));
  EXPECT_EQ(jobs[0].slots, 2);
  EXPECT_EQ(jobs[1].runner->name(), "sph");
  EXPECT_EQ(tail(jobs[1]), (std::vector<std::string>{"--threads", "3", "--engine", "reference"}));
  EXPECT_EQ(jobs[1].slots, 3);
  // The spec's threads over the study's.
  const Spec one = parseSpec(
      "name s;\nscene { mach 0.2; endTime 0.1; writeInterval 0.05; }\nsolvers (openfoam sph);\n"
      "settings { processes 2; threads 1; }\n",
      "s.dict");
  jobs = pendingJobs(one, prepare(one, dir, o, out), dir, o);
  ASSERT_EQ(jobs.size(), 2u);
  EXPECT_EQ(tail(jobs[1]), (std::vector<std::string>{"--threads", "1"}));
  EXPECT_EQ(jobs[1].slots, 1);
}

TEST(Study, RefusesACaseOfMillionsOfStepsAsInitDoes) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  std::ostringstream out;
  const Spec spec = parseSpec(
      "name s;\nscene { cells 32; reynolds 0.001; }\nsolvers (openfoam);\nfigures (ke);\n", "s.dict");
  // The viscous limit h^2 / (4 nu) = 1 / (1024 * 4000): 4096000 steps to t = 1.
  expectError<UsageError>([&] { prepare(spec, dir, {}, out); },
                          "the case would take 4096000 time steps (dt 2.44140625e-07 to t = 1), "
                          "more than 1e6; check --reynolds, --courant and --end-time, or pass "
                          "--allow-long");
  EXPECT_FALSE(fs::exists(dir + "/cases/" + expand(spec).at(0).name));
  StudyOptions o;
  o.allowLong = true;
  const auto cases = prepare(spec, dir, o, out);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_TRUE(fs::exists(dir + "/cases/" + cases[0].name + "/system/controlDict"));
}

// A stand-in for `wctgv run-case ... --solver sph`: it writes the progress line run-case
// writes into its log, waits, and ends without a record (so the pool counts it as failed).
Job fakeSphJob(const std::string& casePath, double reached) {
  std::filesystem::create_directories(casePath);
  std::ostringstream script;
  script << "echo 'progress t = " << reached << "'; sleep 1.2";
  return {casePath, &run::runner("sph", "test"), metrics::Against::Analytic, 1,
          {"/bin/sh", "-c", script.str()}, 1.0};
}

TEST(StudyProgress, ShowsRunsDoneRunningLeftTheirSimulatedTimeAndAnEta) {
  TempDir tmp;
  std::ostringstream out, progress;
  StudyOptions o;
  o.cores = 1;  // one at a time: the second waits while the first runs
  o.progress = &progress;
  o.progressEvery = 0.2;
  const int failures = runJobs({fakeSphJob(tmp / "a", 0.25), fakeSphJob(tmp / "b", 0.5)}, o, out);
  EXPECT_EQ(failures, 2) << out.str();
  const std::string p = progress.str();
  EXPECT_NE(p.find("study: 0 done, 1 running, 1 left; a sph t = 0.25/1"), std::string::npos) << p;
  EXPECT_NE(p.find("study: 1 done, 1 running, 0 left; b sph t = 0.5/1"), std::string::npos) << p;
  // While b runs an ETA is known (a has finished); its value, which depends on the wall clock,
  // is secondsLeft's (the next test).
  EXPECT_TRUE(std::regex_search(p, std::regex("b sph t = 0.5/1; ETA [0-9]+ s"))) << p;
  EXPECT_EQ(p.find("\r"), std::string::npos) << "not redrawn in a log";
}

TEST(StudyProgress, TheEtaIsTheRunningRunsRemainderAndTheMeanRunForEachLeft) {
  // Nothing finished, nothing reached: nothing to estimate from.
  EXPECT_FALSE(secondsLeft({{5, -1, 1}}, {}, 3, 2).has_value());
  // The last run, half-way after 2 s: 2 s more.
  EXPECT_DOUBLE_EQ(secondsLeft({{2, 0.5, 1}}, {}, 0, 1).value(), 2.0);
  // It and 3 runs left of the 4 s mean of those finished, on 2 cores: (2 + 3 * 4) / 2.
  EXPECT_DOUBLE_EQ(secondsLeft({{2, 0.5, 1}}, {3, 5}, 3, 2).value(), 7.0);
  // Fewer runs than cores: spread over the 2 runs, not the 8 cores.
  EXPECT_DOUBLE_EQ(secondsLeft({{2, 0.5, 1}}, {4}, 1, 8).value(), 3.0);
  // None finished: the runs left take the running ones' projected totals (4 s and 8 s), and a
  // run past its end time has nothing left.
  EXPECT_DOUBLE_EQ(secondsLeft({{2, 0.5, 1}, {8, 1.5, 1}}, {}, 2, 4).value(), (2 + 2 * 6.0) / 4);
}

}  // namespace
}  // namespace wctgv::study
