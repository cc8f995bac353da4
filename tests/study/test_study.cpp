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
#include "support/temp_dir.hpp"

namespace wctgv::study {
namespace {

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

// A stand-in for `wctgv run-case ... --solver sph`: it writes the progress line run-case
// writes into its log, waits, and ends without a record (so the pool counts it as failed).
Job fakeSphJob(const std::string& casePath, double reached) {
  std::filesystem::create_directories(casePath);
  std::ostringstream script;
  script << "echo 'progress t = " << reached << "'; sleep 1.2";
  return {casePath, &run::runner("sph", "test"),     metrics::Against::Analytic,
          1,        {"/bin/sh", "-c", script.str()}, 1.0,
          1.0};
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
  // The ETA while b runs: its remaining time from its rate (t = 0.5 of 1 after its elapsed
  // time), at most the 1.2 s it sleeps plus the time to start: a few seconds, not minutes.
  std::smatch m;
  ASSERT_TRUE(std::regex_search(p, m, std::regex("b sph t = 0.5/1; ETA ([0-9]+) s"))) << p;
  EXPECT_LE(std::stoi(m[1]), 5) << p;
  EXPECT_EQ(p.find("\r"), std::string::npos) << "not redrawn in a log";
}

}  // namespace
}  // namespace wctgv::study
