// The study directory's lock: a held lock refuses a second study naming the holder, a lock its
// holder left (killed outright) is taken over saying so, and --force keeps the lock it runs under.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "study/lock.hpp"
#include "study/spec.hpp"
#include "study/study.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::study {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

std::string host() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  return name;
}

// The pid of a process that has ended (and been reaped): what a SIGKILLed study leaves.
long deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

std::string holderText(long pid, const std::string& host) {
  return "pid " + std::to_string(pid) + "\nhost " + host + "\n";
}

TEST(StudyLock, ASecondStudyIsRefusedNamingTheDirectoryAndTheHolder) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  std::ostringstream warn;
  const StudyLock first(dir, warn);
  EXPECT_EQ(readFile(dir + "/.lock"), holderText(::getpid(), host()));
  expectError<LockHeld>([&] { StudyLock second(dir, warn); },
                        dir + ": being written by another study (pid " +
                            std::to_string(::getpid()) + " on host " + host() +
                            "); wait until it finishes, or stop it");
  try {
    StudyLock second(dir, warn);
  } catch (const LockHeld& e) {
    EXPECT_EQ(e.holder().pid, ::getpid());
    EXPECT_EQ(e.exitCode(), 4);
  }
  EXPECT_EQ(warn.str(), "");
  const auto holder = lockHolder(dir);
  ASSERT_TRUE(holder);
  EXPECT_EQ(holder->text(), "pid " + std::to_string(::getpid()) + " on host " + host());
  // The refused one left the holder's file as it was.
  EXPECT_EQ(readFile(dir + "/.lock"), holderText(::getpid(), host()));
}

TEST(StudyLock, IsReleasedWithTheFileAndADirectoryItMadeForNothing) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  std::ostringstream warn;
  { const StudyLock lock(dir, warn); }
  EXPECT_FALSE(fs::exists(dir)) << "the directory it made, empty, stays";
  EXPECT_FALSE(lockHolder(dir));
  fs::create_directories(dir);
  writeFileAtomic(dir + "/study.dict", "x");
  { const StudyLock lock(dir, warn); }
  EXPECT_FALSE(fs::exists(dir + "/.lock"));
  EXPECT_TRUE(fs::exists(dir + "/study.dict"));
  const StudyLock again(dir, warn);  // released: a later study takes it without a word
  EXPECT_EQ(warn.str(), "");
}

TEST(StudyLock, ALockItsHolderLeftIsTakenOverSayingSo) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  fs::create_directories(dir);
  const long dead = deadPid();
  writeFileAtomic(dir + "/.lock", holderText(dead, host()));
  EXPECT_FALSE(lockHolder(dir)) << "a lock file nobody holds is no writer";
  std::ostringstream warn;
  {
    const StudyLock lock(dir, warn);
    EXPECT_EQ(warn.str(), "wctgv: warning: " + dir + ": taking over the lock of pid " +
                              std::to_string(dead) + " on host " + host() +
                              ", which ended without releasing it\n");
    EXPECT_EQ(readFile(dir + "/.lock"), holderText(::getpid(), host()));
  }
  EXPECT_FALSE(fs::exists(dir + "/.lock"));
}

// A study killed alone leaves its runs, which inherited the lock, writing: refused until they end.
TEST(StudyLock, TheRunsOfAStudyThatIsGoneStillHoldIt) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  fs::create_directories(dir);
  const long dead = deadPid();
  writeFileAtomic(dir + "/.lock", holderText(dead, host()));
  const int fd = ::open((dir + "/.lock").c_str(), O_RDWR);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  std::ostringstream warn;
  expectError<LockHeld>(
      [&] { StudyLock lock(dir, warn); },
      dir + ": being written by the runs of a study that ended without them (pid " +
          std::to_string(dead) + " on host " + host() + "); wait until they finish, or stop them");
  ::close(fd);
  const StudyLock lock(dir, warn);  // they ended
  EXPECT_NE(warn.str().find("taking over the lock of pid " + std::to_string(dead)),
            std::string::npos);
}

TEST(StudyLock, ALockLeftOnAnotherHostIsNotTakenOver) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  fs::create_directories(dir);
  writeFileAtomic(dir + "/.lock", holderText(4242, "elsewhere.example"));
  std::ostringstream warn;
  expectError<LockHeld>([&] { StudyLock lock(dir, warn); },
                        dir +
                            ": locked by a study on another host (pid 4242 on host "
                            "elsewhere.example); from " +
                            host() +
                            " it cannot be told whether that one still runs: if not, "
                            "remove " +
                            dir + "/.lock");
  EXPECT_EQ(readFile(dir + "/.lock"), holderText(4242, "elsewhere.example"));
}

// The lock lives in the directory it guards: preparing the study (--force included) keeps it.
TEST(StudyLock, PreparingTheStudyKeepsTheLock) {
  TempDir tmp;
  const std::string dir = tmp / "s";
  const Spec spec = parseSpec(
      "name s;\nscene { mach 0.2; endTime 0.1; writeInterval 0.05; }\nvary { cells (8); }\n"
      "solvers (openfoam);\nfigures (ke);\n",
      "s.dict");
  std::ostringstream warn, out;
  const StudyLock lock(dir, warn);
  prepare(spec, dir, {}, out);  // a directory holding just the lock is a new study's
  StudyOptions force;
  force.force = true;
  prepare(spec, dir, force, out);
  EXPECT_EQ(readFile(dir + "/.lock"), holderText(::getpid(), host()));
  expectError<LockHeld>([&] { StudyLock second(dir, warn); }, dir + ": being written by another");
}

}  // namespace
}  // namespace wctgv::study
