// Interrupt safety through the real executable: SIGINT/SIGTERM during `wctgv init` and
// `wctgv sph`, SIGKILL during init and during a study (whose lock the rerun takes over), and a
// second study on a directory being written. The signal is sent once the run has visibly started
// (its staging directory or first time directory exists), never after a fixed delay.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "core/fs.hpp"
#include "foam/scene_dict.hpp"
#include "sph/output.hpp"
#include "study/lock.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace wctgv {
namespace {

using testing::Child;
using testing::runProcess;
using testing::TempDir;

std::vector<std::string> hiddenIn(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string()[0] == '.') names.push_back(e.path().filename().string());
  return names;
}

// Polls until `ready` holds or the child has ended; false when it ended first.
template <class Ready>
bool waitFor(Child& child, Ready ready) {
  while (child.running()) {
    if (ready()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return ready();
}

bool stagingExists(const std::string& dir, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().filename().string().rfind("." + name + ".wctgv-", 0) == 0) return true;
  return false;
}

class Interrupt : public ::testing::TestWithParam<int> {};

TEST_P(Interrupt, InitStopsCleanlyAndARerunSucceeds) {
  const int signo = GetParam();
  TempDir tmp, logs;
  const std::string dir = tmp / "runs";
  fs::create_directories(dir);
  {
    // 512^2 takes long enough to be caught while writing the mesh, and under a sanitizer too.
    Child child({WCTGV_EXECUTABLE, "init", dir + "/big", "--cells", "512"}, logs.path());
    ASSERT_TRUE(waitFor(child, [&] { return stagingExists(dir, "big"); }))
        << "init ended before its staging directory was seen";
    child.signal(signo);
    const auto r = child.wait();
    EXPECT_EQ(r.exitCode, 130) << r.err;
    EXPECT_EQ(r.err, "wctgv: error: " + dir + "/big: interrupted by " +
                         (signo == SIGINT ? "SIGINT" : "SIGTERM") + "\n");
  }
  EXPECT_FALSE(fs::exists(dir + "/big"));
  EXPECT_TRUE(hiddenIn(dir).empty()) << "left behind: " << hiddenIn(dir)[0];

  const auto again =
      runProcess({WCTGV_EXECUTABLE, "init", dir + "/big", "--cells", "8"}, logs.path());
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_EQ(foam::readScene(dir + "/big").cells, 8);
}

INSTANTIATE_TEST_SUITE_P(Signals, Interrupt, ::testing::Values(SIGINT, SIGTERM),
                         [](const auto& param) {
                           return param.param == SIGINT ? "SIGINT" : "SIGTERM";
                         });

// SIGKILL cannot be caught: the staging directory stays, and the next init of the same case
// sweeps it away (its process is gone) instead of tripping over it.
TEST(InterruptKill, AStaleStagingDirectoryIsSweptByTheNextInit) {
  TempDir tmp, logs;
  const std::string dir = tmp / "runs";
  fs::create_directories(dir);
  {
    Child child({WCTGV_EXECUTABLE, "init", dir + "/big", "--cells", "512"}, logs.path());
    ASSERT_TRUE(waitFor(child, [&] { return stagingExists(dir, "big"); }));
    child.signal(SIGKILL);
    const auto r = child.wait();
    EXPECT_EQ(r.signal, SIGKILL);
  }
  ASSERT_EQ(hiddenIn(dir).size(), 1u) << "expected the killed run's staging directory";
  EXPECT_FALSE(fs::exists(dir + "/big"));
  const auto again =
      runProcess({WCTGV_EXECUTABLE, "init", dir + "/big", "--cells", "8"}, logs.path());
  EXPECT_EQ(again.exitCode, 0) << again.err;
  EXPECT_TRUE(hiddenIn(dir).empty()) << "not swept: " << hiddenIn(dir)[0];
  EXPECT_EQ(foam::readScene(dir + "/big").cells, 8);
}

std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

// Two SPH runs of about half a second each (more under a sanitizer), one after the other.
std::string writeStudySpec(const std::string& dir) {
  const std::string spec = dir + "/k.dict";
  writeFileAtomic(spec,
                  "name k;\nscene { mach 0.1; reynolds 100; endTime 1; writeInterval 0.25; }\n"
                  "vary { cells (32); initialState (classic wc); }\nsolvers (sph);\n"
                  "figures (ke);\n");
  return spec;
}

std::string sphRecord(const std::string& study, const std::string& name) {
  return study + "/cases/cells-32_initialState-" + name + "/postProcessing/wctgv-sph/run";
}

// results.csv without its wall and CPU times (columns 4 and 5): what a rerun must reproduce.
std::string resultsWithoutTimes(const std::string& study) {
  std::istringstream in(readFile(study + "/results.csv"));
  std::string out;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream fields(line);
    for (std::string c; std::getline(fields, c, ',');) cells.push_back(c);
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (i != 3 && i != 4) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

TEST(StudyLockCli, ASecondStudyOnTheDirectoryIsRefusedAndTheFirstFinishes) {
  TempDir tmp, logs, logs2;
  const std::string spec = writeStudySpec(tmp.path()), dir = tmp / "s";
  Child first({WCTGV_EXECUTABLE, "study", spec, dir, "--cores", "1"}, logs.path());
  ASSERT_TRUE(waitFor(first, [&] { return study::lockHolder(dir).has_value(); }))
      << "the study ended before its lock was seen";
  const std::string holder = "pid " + std::to_string(first.pid()) + " on host " + host();
  const auto second = runProcess({WCTGV_EXECUTABLE, "study", spec, dir}, logs2.path());
  const auto report = runProcess({WCTGV_EXECUTABLE, "report", dir}, logs2.path());
  ASSERT_TRUE(first.running()) << "the first study ended before the second was refused";
  EXPECT_EQ(second.exitCode, 4) << second.err;
  EXPECT_EQ(second.err, "wctgv: error: " + dir + ": being written by another study (" + holder +
                            "); wait until it finishes, or stop it\n");
  EXPECT_EQ(second.out, "");
  EXPECT_EQ(report.exitCode, 4) << report.err;
  EXPECT_EQ(report.err, "wctgv: error: " + dir +
                            "/summary.json: not written yet: a study is "
                            "writing " +
                            dir + " (" + holder + "); report when it has finished\n");
  const auto r = first.wait();
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find(dir + ": 2 runs (2 ok, 0 failed, 0 not run)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir + "/.lock"));

  // With a summary.json from an earlier collection, a report while a study writes is made, with
  // a warning (the figures' script stubbed: the lock is under test, not matplotlib).
  std::ostringstream warn;
  const study::StudyLock writer(dir, warn);
  fs::create_directories(tmp / "scripts");
  writeFileAtomic(tmp / "scripts/report.py", "import sys\n");
  ::setenv("WCTGV_SCRIPTS_DIR", (tmp / "scripts").c_str(), 1);
  const auto during = runProcess({WCTGV_EXECUTABLE, "report", dir}, logs2.path());
  ::unsetenv("WCTGV_SCRIPTS_DIR");
  EXPECT_EQ(during.exitCode, 0) << during.err;
  EXPECT_EQ(during.err, "wctgv: warning: " + dir + ": a study is writing it (pid " +
                            std::to_string(::getpid()) + " on host " + host() +
                            "); this report is of the runs its summary.json had when it "
                            "started, not of those it is making\n");
}

// SIGKILL (the OOM killer, a lost node) to the study and its runs between two runs: the lock
// file stays with nobody holding it, and the rerun takes it over, makes just the run that did
// not finish, and ends with results equal, bit for bit, to those of a study never stopped.
TEST(InterruptKill, AStudyKilledOutrightIsTakenOverAndResumesToTheSameResults) {
  TempDir tmp, logs;
  const std::string spec = writeStudySpec(tmp.path()), dir = tmp / "killed";
  long pid = 0;
  {
    Child child({WCTGV_EXECUTABLE, "study", spec, dir, "--cores", "1"}, logs.path(), true);
    pid = child.pid();
    ASSERT_TRUE(waitFor(child, [&] { return fs::exists(sphRecord(dir, "classic")); }))
        << "the study ended before its first run did";
    child.signalGroup(SIGKILL);
    EXPECT_EQ(child.wait().signal, SIGKILL);
  }
  ASSERT_FALSE(fs::exists(sphRecord(dir, "wc"))) << "the second run finished before the kill";
  EXPECT_EQ(readFile(dir + "/.lock"), "pid " + std::to_string(pid) + "\nhost " + host() + "\n");
  // Its run, which holds the lock too, ends a moment after the study: then nobody holds it.
  for (int i = 0; i < 1000 && study::lockHolder(dir); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_FALSE(study::lockHolder(dir));

  const auto rerun = runProcess({WCTGV_EXECUTABLE, "study", spec, dir}, logs.path());
  EXPECT_EQ(rerun.exitCode, 0) << rerun.err;
  EXPECT_EQ(rerun.err, "wctgv: warning: " + dir + ": taking over the lock of pid " +
                           std::to_string(pid) + " on host " + host() +
                           ", which ended without releasing it\n");
  EXPECT_NE(rerun.out.find(dir + ": 2 cases, 1 runs to make"), std::string::npos) << rerun.out;
  EXPECT_FALSE(fs::exists(dir + "/.lock"));

  const std::string whole = tmp / "whole";
  const auto once = runProcess({WCTGV_EXECUTABLE, "study", spec, whole}, logs.path());
  ASSERT_EQ(once.exitCode, 0) << once.err;
  const std::string a = resultsWithoutTimes(dir), b = resultsWithoutTimes(whole);
  EXPECT_GT(std::count(a.begin(), a.end(), '\n'), 8) << a;
  EXPECT_EQ(a, b);
}

std::vector<std::string> timeDirs(const std::string& sphDir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(sphDir))
    if (e.is_directory()) names.push_back(e.path().filename().string());  // not particles.pvd
  std::sort(names.begin(), names.end(),
            [](const std::string& a, const std::string& b) { return std::stod(a) < std::stod(b); });
  return names;
}

long csvRows(const std::string& file) {
  std::ifstream in(file);
  long lines = 0;
  for (std::string l; std::getline(in, l);) ++lines;
  return lines - 1;  // the header
}

TEST(InterruptSph, StopsAfterAStepWithEveryWrittenTimeCompleteAndMeasured) {
  TempDir tmp, logs;
  const std::string c = tmp / "case";
  auto init = runProcess(
      {WCTGV_EXECUTABLE, "init", c, "--cells", "32", "--end-time", "5", "--write-interval", "0.01"},
      logs.path());
  ASSERT_EQ(init.exitCode, 0) << init.err;
  {
    Child child({WCTGV_EXECUTABLE, "sph", c, "--threads", "1"}, logs.path());
    ASSERT_TRUE(waitFor(child, [&] { return fs::exists(c + "/sph/0.01"); }));
    child.signal(SIGINT);
    const auto r = child.wait();
    EXPECT_EQ(r.exitCode, 130) << r.err;
    EXPECT_EQ(r.err.rfind("wctgv: error: " + c + ": sph: interrupted by SIGINT at t = ", 0), 0u)
        << r.err;
    EXPECT_NE(r.err.find("complete times kept in " + c + "/sph/"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  }
  // Every time directory is whole and readable, none is hidden or partial, and each is a row.
  const Scene scene = foam::readScene(c);
  EXPECT_TRUE(hiddenIn(c + "/sph").empty()) << hiddenIn(c + "/sph")[0];
  const auto times = timeDirs(c + "/sph");
  ASSERT_GE(times.size(), 2u);
  for (const auto& t : times) {
    SCOPED_TRACE(t);
    double time = -1;
    const auto p = sph::readParticles(c + "/sph/" + t + "/particles", scene.scales, time);
    EXPECT_EQ(p.size(), 1024u);
    EXPECT_NEAR(time, std::stod(t), 1e-12);
    EXPECT_TRUE(fs::is_regular_file(c + "/sph/" + t + "/particles.vtp"));
  }
  EXPECT_EQ(csvRows(c + "/postProcessing/wctgv-sph/errors.csv"), static_cast<long>(times.size()));
  // ParaView's series lists exactly the times kept.
  const std::string pvd = readFile(c + "/sph/particles.pvd");
  long listed = 0;
  for (std::size_t at = 0; (at = pvd.find("<DataSet ", at)) != std::string::npos; ++at) ++listed;
  EXPECT_EQ(listed, static_cast<long>(times.size())) << pvd;
  for (const auto& t : times)
    EXPECT_NE(pvd.find("file=\"" + t + "/particles.vtp\""), std::string::npos) << t;

  // A rerun (shortened, so the test stays short) starts clean: the earlier run's later times go.
  const std::string dictPath = foam::sceneDictPath(c);
  writeFileAtomic(dictPath, std::regex_replace(readFile(dictPath), std::regex("\nendTime +5;"),
                                               "\nendTime 0.02;"));
  const auto rerun = runProcess({WCTGV_EXECUTABLE, "sph", c, "--threads", "1"}, logs.path());
  EXPECT_EQ(rerun.exitCode, 0) << rerun.err;
  EXPECT_EQ(timeDirs(c + "/sph"), (std::vector<std::string>{"0", "0.01", "0.02"}));
  EXPECT_EQ(csvRows(c + "/postProcessing/wctgv-sph/errors.csv"), 3);
}

}  // namespace
}  // namespace wctgv
