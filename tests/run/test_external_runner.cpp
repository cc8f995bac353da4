// The `external` runner with real commands: the shell, a copy of the exported state as the
// "code", one that fails, and a wctgvDict whose external block is wrong.
#include <gtest/gtest.h>

#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "run/runner.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::run {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

std::string makeCase(const TempDir& tmp, const std::string& command, const std::string& state) {
  Scene s;
  s.cells = 8;
  s.endTime = 0.1;
  s.writeInterval = 0.1;
  s.external.label = "copier";
  s.external.command = command;
  s.external.state = state;
  const std::string c = tmp / "c";
  foam::writeCase(c, s, false);
  return c;
}

TEST(ExternalRunner, RunsTheCommandOnTheExportedStateAndMeasuresWhatItWrote) {
  TempDir tmp;
  // A "code" that hands back its initial state as its only output, at t = 0.
  const std::string c = makeCase(tmp, "cp {state} {output}/ && echo {cells} {mach} {endTime}", "vtp");
  std::ostringstream log;
  Quiet quiet;
  const RunResult r = runCase(runner("external", "x"), c, {}, quiet, log);
  EXPECT_TRUE(r.record.ok) << r.record.message;
  ASSERT_EQ(r.times.size(), 1u);
  EXPECT_LE(r.times[0].U.l2, 1e-14);
  EXPECT_LE(r.times[0].p.l2, 1e-14);
  EXPECT_EQ(runner("external", "x").solverName(r.scene), "copier");
  // The placeholders were filled in, the command's output kept in its log.
  EXPECT_EQ(readFile(c + "/external/log"), "8 0.1 0.1\n");
  EXPECT_TRUE(fs::exists(c + "/postProcessing/wctgv-external/errors.csv"));
  EXPECT_TRUE(readRunRecord(c + "/postProcessing/wctgv-external").has_value());
  // Measuring it again reads the same output.
  MeasureOptions mo;
  const Measured again = runner("external", "x").measure(c, mo, log);
  ASSERT_EQ(again.times.size(), 1u);
  EXPECT_EQ(again.times[0].U.l2, r.times[0].U.l2);
}

TEST(ExternalRunner, AFailingCommandIsAFailedRunWithItsLog) {
  TempDir tmp;
  const std::string c = makeCase(tmp, "echo diverged >&2; exit 3", "csv");
  std::ostringstream log;
  Quiet quiet;
  const RunResult r = runCase(runner("external", "x"), c, {}, quiet, log);
  EXPECT_FALSE(r.record.ok);
  EXPECT_NE(r.record.message.find("copier exited with status 3 (log: "), std::string::npos)
      << r.record.message;
  EXPECT_EQ(readFile(c + "/external/log"), "diverged\n");
}

TEST(ExternalRunner, ABadExternalBlockIsAnInputErrorBeforeAnythingRuns) {
  TempDir tmp;
  const std::string c = makeCase(tmp, "touch ran; run {nosuch}", "csv");
  std::ostringstream log;
  Quiet quiet;
  expectError<InputError>([&] { runCase(runner("external", "x"), c, {}, quiet, log); },
                          c + "/system/wctgvDict: external.command: unknown placeholder "
                              "'{nosuch}'; expected one of {state}, {output}");
  EXPECT_FALSE(fs::exists(c + "/ran"));
  TempDir other;
  const std::string e = makeCase(other, "", "csv");
  expectError<InputError>([&] { runCase(runner("external", "x"), e, {}, quiet, log); },
                          e + "/system/wctgvDict: external.command: empty: set it to the command");
}

}  // namespace
}  // namespace wctgv::run
