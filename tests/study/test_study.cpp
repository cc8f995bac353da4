// The study's job pool: its progress line while runs are in flight.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <sstream>

#include "run/runner.hpp"
#include "study/study.hpp"
#include "support/temp_dir.hpp"

namespace wctgv {
namespace {

using wctgv::testing::TempDir;

// A stand-in for `wctgv run-case ... --solver sph`: it writes the progress line run-case
// writes into its log, waits, and ends without a record (so the pool counts it as failed).
study::Job fakeSphJob(const std::string& casePath, double reached) {
  std::filesystem::create_directories(casePath);
  std::ostringstream script;
  script << "echo 'progress t = " << reached << "'; sleep 1.2";
  return {casePath, &run::runner("sph", "test"), 1, {"/bin/sh", "-c", script.str()}, 1.0, 1.0};
}

TEST(StudyProgress, ShowsRunsDoneRunningLeftTheirSimulatedTimeAndAnEta) {
  TempDir tmp;
  std::ostringstream out, progress;
  study::StudyOptions o;
  o.cores = 1;  // one at a time: the second waits while the first runs
  o.progress = &progress;
  o.progressEvery = 0.2;
  const int failures =
      study::runJobs({fakeSphJob(tmp / "a", 0.25), fakeSphJob(tmp / "b", 0.5)}, o, out);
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
}  // namespace wctgv
