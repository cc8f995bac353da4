#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "cli/init.hpp"
#include "core/error.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::cli {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

InitOptions options(const std::string& path) {
  InitOptions o;
  o.casePath = path;
  o.cells = 8;
  o.endTime = 0.1;
  o.writeInterval = 0.05;
  return o;
}

void run(const InitOptions& o) {
  std::ostringstream out, err;
  runInit(o, out, err);
}

TEST(InitCommand, WritesTheCaseAndSaysWhat) {
  TempDir tmp;
  std::ostringstream out, err;
  runInit(options(tmp / "c"), out, err);
  EXPECT_NE(out.str().find("8x8 cells, sonicLiquidFoam, wc state, Ma 0.1, Re 100"),
            std::string::npos)
      << out.str();
  EXPECT_TRUE(err.str().empty());
  EXPECT_TRUE(std::filesystem::exists(tmp / "c/system/wctgvDict"));
  // The empty file ParaView's OpenFOAM reader opens the case by.
  ASSERT_TRUE(std::filesystem::exists(tmp / "c/c.foam"));
  EXPECT_EQ(std::filesystem::file_size(tmp / "c/c.foam"), 0u);
}

TEST(InitCommand, PrintsThePlannedStepsAndTheNextCommand) {
  TempDir tmp;
  std::ostringstream out, err;
  runInit(options(tmp / "c"), out, err);
  // dt = 0.2 h / (1/Ma + 1) = 0.025 / 11, shortened to fill 0.05 whole: 22 steps per write.
  EXPECT_NE(out.str().find("dt 0.002273 (dimensionless), 44 steps,"), std::string::npos)
      << out.str();
  EXPECT_NE(
      out.str().find("\nnext: wctgv run-case " + tmp / "c" +
                     " --solver openfoam (or --solver sph), then wctgv errors " + tmp / "c" + "\n"),
      std::string::npos)
      << out.str();
}

TEST(InitCommand, MoreThanAMillionStepsNeedAllowLong) {
  TempDir tmp;
  InitOptions o = options(tmp / "c");
  o.cells = 64;
  o.endTime = 1;
  o.writeInterval = 0.1;
  o.reynolds = "0.001";
  // The viscous limit h^2 / (4 nu) = 1 / (4096 * 4000): 16384000 steps to t = 1.
  expectError<UsageError>([&] { run(o); },
                          "the case would take 16384000 time steps (dt 6.103515625e-08 to t = 1), "
                          "more than 1e6; check --reynolds, --courant and --end-time, or pass "
                          "--allow-long");
  EXPECT_FALSE(std::filesystem::exists(tmp / "c"));
  o.allowLong = true;
  std::ostringstream out, err;
  runInit(o, out, err);
  EXPECT_NE(out.str().find(", 16384000 steps,"), std::string::npos) << out.str();
}

TEST(InitCommand, WarnsAboveMachPointThree) {
  TempDir tmp;
  InitOptions o = options(tmp / "c");
  o.mach = 0.5;
  std::ostringstream out, err;
  runInit(o, out, err);
  EXPECT_NE(err.str().find("warning: --mach 0.5 is above 0.3"), std::string::npos) << err.str();
}

// Each bad input: the message, and no case (nor a staging directory) left behind.
TEST(InitCommand, BadInputIsRejectedAndLeavesNothing) {
  struct Case {
    const char* what;
    void (*mutate)(InitOptions&);
    const char* message;
  };
  const Case cases[] = {
      {"mach 0", [](InitOptions& o) { o.mach = 0; }, "mach: expected a value in (0, 1), got 0"},
      {"mach 1", [](InitOptions& o) { o.mach = 1; }, "mach: expected a value in (0, 1), got 1"},
      {"negative Re", [](InitOptions& o) { o.reynolds = "-10"; },
       "--reynolds: expected a number > 0 or 'inf', got '-10'"},
      {"N < 4", [](InitOptions& o) { o.cells = 3; }, "cells: expected N in [4, 65536], got 3"},
      {"unknown solver", [](InitOptions& o) { o.solver = "icoFoam"; },
       "--solver: expected sonicLiquidFoam or rhoPimpleFoam, got 'icoFoam'"},
      {"unknown init", [](InitOptions& o) { o.init = "incompressible"; },
       "--init: expected initial state wc or classic, got 'incompressible'"},
      {"format", [](InitOptions& o) { o.format = "hdf5"; },
       "--format: expected ascii or binary, got 'hdf5'"},
      {"write interval", [](InitOptions& o) { o.writeInterval = 1.0; },
       "write-interval: expected a value in (0, end-time = 0.1], got 1"},
      {"courant", [](InitOptions& o) { o.courant = -1; },
       "courant: expected a value in (0, 10], got -1"},
      {"density", [](InitOptions& o) { o.density = 0; },
       "density: expected a finite value > 0, got 0"},
  };
  for (const auto& c : cases) {
    TempDir tmp;
    InitOptions o = options(tmp / "c");
    c.mutate(o);
    expectError<UsageError>([&] { run(o); }, c.message);
    EXPECT_TRUE(std::filesystem::is_empty(tmp.path())) << c.what;
  }
}

TEST(InitCommand, ExistingCaseNeedsForce) {
  TempDir tmp;
  run(options(tmp / "c"));
  expectError<IoError>([&] { run(options(tmp / "c")); },
                       "c: exists and is not empty; pass --force to replace it");
  InitOptions o = options(tmp / "c");
  o.force = true;
  o.cells = 12;
  run(o);
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(
                            *std::make_unique<std::ifstream>(tmp / "c/system/wctgvDict")),
                        {})
                .find("cells           12;"),
            std::string::npos);
}

}  // namespace
}  // namespace wctgv::cli
