#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "run/record.hpp"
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
}

}  // namespace
}  // namespace wctgv::study
