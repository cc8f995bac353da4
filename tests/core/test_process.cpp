#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/process.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::process {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

// Runs `fn` in `dir`, then comes back: relative paths are what is under test.
template <class Fn>
void inDirectory(const std::string& dir, Fn&& fn) {
  const auto here = std::filesystem::current_path();
  std::filesystem::current_path(dir);
  try {
    fn();
  } catch (...) {
    std::filesystem::current_path(here);
    throw;
  }
  std::filesystem::current_path(here);
}

// One word for sh whatever it holds: what sh gives back is the string itself (the study's job
// lines and the external command's placeholders are both quoted so).
TEST(Process, AShellQuotedStringIsOneWordThatShGivesBack) {
  TempDir tmp;
  EXPECT_EQ(shellQuoted("/a/b-1.5/run_2.csv"), "/a/b-1.5/run_2.csv");  // as it is: readable
  EXPECT_EQ(shellQuoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shellQuoted(""), "''");
  for (const std::string s :
       {"a b", "it's", "$HOME", "*.vtp", "a\"b", "semi;colon", "", "tab\there"}) {
    const std::string out = tmp / "out";
    const std::string line = "printf %s " + shellQuoted(s) + " > " + shellQuoted(out);
    const int status = run({"sh", "-c", line}, "");
    ASSERT_TRUE(succeeded(status)) << s;
    EXPECT_EQ(readFile(out), s);
  }
}

TEST(Process, ARelativeLogAndDirectoryAreBothRelativeToTheCaller) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "case");
  inDirectory(tmp.path(), [] {
    // As run-case does it: the log inside the case, the child running in the case.
    const int status = run({"sh", "-c", "pwd"}, "case/log.sh", "case");
    EXPECT_TRUE(succeeded(status)) << describe(status);
  });
  const std::string log = readFile(tmp / "case/log.sh");
  EXPECT_EQ(log, std::filesystem::canonical(tmp / "case").string() + "\n");
}

TEST(Process, NotOnPathOnlyWhenTheProgramIsMissing) {
  TempDir tmp;
  expectError<ExternalError>([&] { run({"wctgv-no-such-program"}, tmp / "log", ""); },
                             "wctgv-no-such-program: cannot start: No such file or directory (not "
                             "on PATH: scripts/setup installs OpenFOAM)");
  try {
    run({"sh", "-c", "true"}, tmp / "missing/log", "");
    ADD_FAILURE() << "did not throw";
  } catch (const ExternalError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m, "sh: cannot start: No such file or directory (log " + (tmp / "missing/log") +
                     ", in directory .)");
  }
}

}  // namespace
}  // namespace wctgv::process
