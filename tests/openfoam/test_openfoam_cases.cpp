// The cases `wctgv init` writes, run through the real OpenFOAM v1912 (Debian): checkMesh passes,
// the solver runs a few steps and ends cleanly, and OpenFOAM reads our fields and writes back
// the same values.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/fs.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_reader.hpp"
#include "metrics/case_errors.hpp"
#include "scene/scene.hpp"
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

// A serial 16 x 16 sonicLiquidFoam run to t = 0.01, the reference for the reader tests below.
std::string serialRun(const TempDir& tmp, const std::string& name, FoamFormat format) {
  const std::string dir = tmp / name;
  Scene s;
  s.cells = 16;
  s.format = format;
  s.endTime = 0.01;
  s.writeInterval = 0.005;
  writeCase(dir, s, false);
  EXPECT_EQ(foam(dir, "sonicLiquidFoam", "solver"), 0) << log(dir, "solver");
  return dir;
}

std::vector<double> latest(const std::string& dir, const std::string& field) {
  const CaseReader reader(dir);
  return reader.field(reader.times().back(), field).values;
}

void expectClose(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  EXPECT_LE(worst, tol);
}

TEST(OpenFoamFiles, CompressedAsciiReadsAsThePlainFiles) {
  TempDir tmp;
  const std::string plain = serialRun(tmp, "plain", FoamFormat::Ascii);
  const std::string dir = tmp / "gz";
  fs::copy(plain, dir, fs::copy_options::recursive);
  for (const char* t : {"0.005", "0.01"}) fs::remove_all(dir + "/" + t);
  const std::string control = readFile(dir + "/system/controlDict");
  writeFileAtomic(dir + "/system/controlDict",
                  control.substr(0, control.find("writeCompression")) + "writeCompression on;\n" +
                      control.substr(control.find(';', control.find("writeCompression")) + 1));
  ASSERT_EQ(foam(dir, "sonicLiquidFoam", "solver"), 0) << log(dir, "solver");
  ASSERT_TRUE(fs::exists(dir + "/0.01/U.gz"));
  ASSERT_FALSE(fs::exists(dir + "/0.01/U"));
  for (const char* f : {"U", "p", "rho"}) EXPECT_EQ(latest(dir, f), latest(plain, f)) << f;
}

TEST(OpenFoamFiles, FoamFormatConvertToBinaryReadsTheSameValues) {
  TempDir tmp;
  const std::string ascii = serialRun(tmp, "ascii", FoamFormat::Ascii);
  const std::string dir = tmp / "bin";
  fs::copy(ascii, dir, fs::copy_options::recursive);
  const std::string control = readFile(dir + "/system/controlDict");
  const auto at = control.find("writeFormat");
  writeFileAtomic(dir + "/system/controlDict", control.substr(0, at) + "writeFormat binary;" +
                                                   control.substr(control.find(';', at) + 1));
  ASSERT_EQ(foam(dir, "foamFormatConvert", "convert"), 0) << log(dir, "convert");
  ASSERT_NE(readFile(dir + "/0.01/U").find("format      binary"), std::string::npos);
  ASSERT_NE(readFile(dir + "/constant/polyMesh/faces").find("faceCompactList"), std::string::npos);
  for (const char* f : {"U", "p", "rho"}) EXPECT_EQ(latest(dir, f), latest(ascii, f)) << f;
  const CaseReader a(ascii), b(dir);
  EXPECT_EQ(a.mesh().points, b.mesh().points);
  EXPECT_EQ(a.mesh().faceLabels, b.mesh().faceLabels);
}

TEST(OpenFoamFiles, ParallelRunIsReadWithoutReconstructPar) {
  TempDir tmp;
  const std::string serial = serialRun(tmp, "serial", FoamFormat::Binary);
  const std::string dir = tmp / "parallel";
  Scene s;
  s.cells = 16;
  s.format = FoamFormat::Binary;
  s.endTime = 0.01;
  s.writeInterval = 0.005;
  writeCase(dir, s, false);
  writeFileAtomic(
      dir + "/system/decomposeParDict",
      "FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }\n"
      "numberOfSubdomains 2;\nmethod simple;\nsimpleCoeffs { n (2 1 1); delta 0.001; }\n");
  ASSERT_EQ(foam(dir, "decomposePar", "decomposePar"), 0) << log(dir, "decomposePar");
  ASSERT_EQ(foam(dir,
                 "mpirun --allow-run-as-root --oversubscribe -np 2 -x WM_PROJECT_DIR "
                 "sonicLiquidFoam -parallel",
                 "solver"),
            0)
      << log(dir, "solver");
  const CaseReader reader(dir);
  ASSERT_TRUE(reader.decomposed());
  EXPECT_EQ(reader.processors(), 2);
  EXPECT_EQ(reader.times().back().name, "0.01");
  // The processor patches carry binary value lists that the reader must skip.
  EXPECT_NE(readFile(dir + "/processor0/0.01/U").find("procBoundary0to1"), std::string::npos);
  // Same solution up to the linear solvers' convergence, which a parallel run (processor-local
  // DILU) reaches by another path: measured max differences U 2.0e-9, p 3.2e-8 on O(1) fields. A
  // wrong scatter would differ by O(1).
  for (const char* f : {"U", "p", "rho"}) expectClose(latest(dir, f), latest(serial, f), 1e-7);
}

}  // namespace
}  // namespace wctgv::foam
