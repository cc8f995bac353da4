// The cases `wctgv init` writes, run through the real OpenFOAM v1912 (Debian): checkMesh passes,
// the solver runs a few steps and ends cleanly, and OpenFOAM reads our fields and writes back
// the same values.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/fs.hpp"
#include "core/scene.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_reader.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::TempDir;

// Runs an OpenFOAM utility in `dir`, its output in `dir/log.NAME`; the exit status.
int foam(const std::string& dir, const std::string& command, const std::string& logName) {
  setenv("WM_PROJECT_DIR", "/usr/share/openfoam", 0);
  const std::string cmd = "cd '" + dir + "' && " + command + " > log." + logName + " 2>&1";
  return std::system(cmd.c_str());
}

std::string log(const std::string& dir, const std::string& name) {
  return readFile(dir + "/log." + name);
}

struct Variant {
  FoamSolver solver;
  FoamFormat format;
};

class OpenFoamCase : public ::testing::TestWithParam<Variant> {};

TEST_P(OpenFoamCase, ChecksRunsAndReadsBackWhatWeWrote) {
  const Variant v = GetParam();
  TempDir tmp;
  const std::string dir = tmp / "case";
  Scene s;
  s.cells = 16;
  s.solver = v.solver;
  s.viscousForm = viscousFormOf(v.solver);
  s.format = v.format;
  s.scales.mach = 0.1;
  s.scales.reynolds = 100;
  s.endTime = 0.01;
  s.writeInterval = 0.005;
  writeCase(dir, s, false);
  const FieldFile U0 = readField(dir + "/0/U"), p0 = readField(dir + "/0/p");

  ASSERT_EQ(foam(dir, "checkMesh", "checkMesh"), 0) << log(dir, "checkMesh");
  EXPECT_NE(log(dir, "checkMesh").find("Mesh OK."), std::string::npos) << log(dir, "checkMesh");

  ASSERT_EQ(foam(dir, toString(v.solver), "solver"), 0) << log(dir, "solver");
  const std::string solverLog = log(dir, "solver");
  EXPECT_NE(solverLog.find("\nEnd"), std::string::npos) << solverLog;
  EXPECT_EQ(solverLog.find("FOAM FATAL"), std::string::npos) << solverLog;
  EXPECT_EQ(solverLog.find("FOAM Warning"), std::string::npos) << solverLog;
  for (const char* t : {"0.005", "0.01"}) {
    EXPECT_TRUE(fs::exists(dir + "/" + t + "/U")) << t;
    EXPECT_TRUE(fs::exists(dir + "/" + t + "/p")) << t;
  }
  // The velocity after two steps is finite and still the vortex: |U| peak near F(t) = 0.99.
  const FieldFile U1 = readField(dir + "/0.01/U");
  double peak = 0.0;
  for (double x : U1.values) peak = std::max(peak, std::abs(x));
  EXPECT_NEAR(peak, 0.99 * 0.95, 0.05);

  if (v.solver == FoamSolver::RhoPimpleFoam) {
    // rho depends on p alone and mu is constant, so T never feeds back into the flow; it only
    // collects the dissipated kinetic energy (Cv = 1000 keeps that below 1e-4 K by t = 0.2).
    const FieldFile T = readField(dir + "/0.01/T");
    for (double x : T.values) EXPECT_NEAR(x, 300.0, 1e-5);
  }

  // OpenFOAM reads 0/ and writes it again in its own format: the values must survive exactly.
  ASSERT_EQ(foam(dir, "foamFormatConvert -time 0", "convert"), 0) << log(dir, "convert");
  EXPECT_NE(log(dir, "convert").find("Writing U"), std::string::npos) << log(dir, "convert");
  EXPECT_EQ(readField(dir + "/0/U").values, U0.values);
  EXPECT_EQ(readField(dir + "/0/p").values, p0.values);
}

INSTANTIATE_TEST_SUITE_P(Solvers, OpenFoamCase,
                         ::testing::Values(Variant{FoamSolver::SonicLiquidFoam, FoamFormat::Ascii},
                                           Variant{FoamSolver::SonicLiquidFoam, FoamFormat::Binary},
                                           Variant{FoamSolver::RhoPimpleFoam, FoamFormat::Ascii},
                                           Variant{FoamSolver::RhoPimpleFoam, FoamFormat::Binary}),
                         [](const auto& param) {
                           return std::string(toString(param.param.solver)) + "_" +
                                  toString(param.param.format);
                         });

}  // namespace
}  // namespace wctgv::foam
