// The cases `wctgv init` writes, run through the real OpenFOAM v1912 (Debian): checkMesh passes,
// the solver runs a few steps and ends cleanly, OpenFOAM reads our fields and writes back the
// same values, and names the written times as the write times.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string>

#include "core/fs.hpp"
#include "core/time.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/centre_probes.hpp"
#include "foam/field_reader.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/centre_history.hpp"
#include "metrics/centre_spectrum.hpp"
#include "run/runner.hpp"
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
  // The velocity at t = 0.01 is the vortex decayed by F(t) = exp(-8 pi^2 t / Re), cell by cell, to
  // the 16^2 scheme's own error: measured 1.12e-3 of the peak for both solvers (0.5% would be a
  // solver that loses the vortex's viscous decay; the peak within 5%, as before, saw far less).
  const FieldFile U1 = readField(dir + "/0.01/U");
  ASSERT_EQ(U1.values.size(), U0.values.size());
  const double F = std::exp(-8.0 * M_PI * M_PI * 0.01 / s.scales.reynolds);
  double peak = 0.0, off = 0.0;
  for (std::size_t k = 0; k < U0.values.size(); ++k) {
    peak = std::max(peak, std::abs(U0.values[k]));
    off = std::max(off, std::abs(U1.values[k] - F * U0.values[k]));
  }
  EXPECT_LT(off / peak, 2e-3);
  EXPECT_GT(off / peak, 1e-5) << "the solver stepped: the field is not the start's copy";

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

// The centre pressure at every step from the function objects writeCase puts in controlDict: a
// row per step from t = 0, at each written time errors.csv's pCentre (both from 17 digits of
// the same doubles); the exact mean the analytic 0, which the cell averages' volume mean gives to
// round-off (256 values of O(0.25): 1e-14 bounds it). A case without the function objects, as
// cases were written before them, measures from its written times and says so in one line.
TEST(OpenFoamFiles, TheCentreHistoryHasEveryStepAndAgreesWithTheWrittenTimes) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  Scene s;
  s.cells = 16;
  s.endTime = 0.02;
  s.writeInterval = 0.01;
  writeCase(dir, s, false);
  ASSERT_EQ(foam(dir, "sonicLiquidFoam", "solver"), 0) << log(dir, "solver");
  std::ostringstream out;
  const run::Runner& openfoam = run::runner("openfoam", "test");
  const run::Measured m = openfoam.measure(dir, {}, out);
  EXPECT_EQ(out.str().find("warning"), std::string::npos) << out.str();
  ASSERT_TRUE(m.history);
  const std::string results = openfoam.resultsDir(dir);
  const metrics::CentreHistory h = metrics::readCentreCsv(results + "/centre.csv");
  ASSERT_EQ(h.size(), static_cast<std::size_t>(plannedSteps(s)) + 1);
  EXPECT_EQ(h[0].time, 0.0);
  ASSERT_EQ(m.times.size(), 3u);
  const metrics::AnalyticExact exact(s.solutionParameters());
  for (const metrics::TimeErrors& t : m.times) {
    const auto row = std::find_if(
        h.begin(), h.end(), [&](const metrics::CentreRow& r) { return sameTime(r.time, t.time); });
    ASSERT_NE(row, h.end()) << t.time;
    EXPECT_EQ(row->pCentre, t.pCentre) << t.time;
    EXPECT_NEAR(row->pMean, t.pMean, 1e-14) << t.time;
    EXPECT_NEAR(t.pMeanExact, exact.meanPressure(t.time), 1e-14) << t.time;
  }
  const std::string summary = readFile(results + "/summary.json");
  EXPECT_NE(summary.find("\"acousticNoiseFrom\": \"history\""), std::string::npos) << summary;

  // Files that stop short of the written times (a run restarted from a later time writes its
  // own under that time): the noise from the written times, with a warning.
  const auto files = readCentreFiles(dir);
  ASSERT_TRUE(files);
  for (const std::string& path : {files->probesPath, files->meanPath}) {
    const std::string text = readFile(path);
    std::size_t cut = 0;
    for (int rows = 0; rows < 25; ++rows) cut = text.find('\n', cut) + 1;  // header and a few
    writeFileAtomic(path, text.substr(0, cut));
  }
  std::ostringstream shorter;
  EXPECT_FALSE(openfoam.measure(dir, {}, shorter).history);
  EXPECT_NE(shorter.str().find("wctgv: warning: " + files->probesPath + ": ends at t = "),
            std::string::npos)
      << shorter.str();
  EXPECT_NE(shorter.str().find(", before the latest written time 0.02 (a run restarted later?): "
                               "the acoustic noise is from the written times alone\n"),
            std::string::npos)
      << shorter.str();

  // As a case written before the function objects: none in controlDict, none of their output.
  const std::string control = readFile(dir + "/system/controlDict");
  writeFileAtomic(dir + "/system/controlDict",
                  control.substr(0, control.find("\n// wctgv: the centre pressure")));
  removeCentreFiles(dir);
  std::ostringstream older;
  EXPECT_FALSE(openfoam.measure(dir, {}, older).history);
  EXPECT_NE(older.str().find("wctgv: warning: " + dir +
                             "/system/controlDict: no centre-pressure function objects (a case "
                             "written before wctgv init added them): the acoustic noise is from "
                             "the written times alone\n"),
            std::string::npos)
      << older.str();
  EXPECT_NE(readFile(results + "/summary.json").find("\"acousticNoiseFrom\": \"writes\""),
            std::string::npos);
  EXPECT_FALSE(fs::exists(results + "/centre.csv"));
}

// The names of the written times are the write times: 900 steps of 4^2 (Ma 0.5, Courant 0.8) to
// t = 60, whose sum of deltaT ends 1.3e-12 past 60, which 12 digits named 60.000000000001 (the
// cheapest case found to show it; 24^2 to t = 6, 35 s, wrote 5.999999999999). The errors are
// measured at each of them, the solver's own time (uniform/time) within round-off of the name.
TEST(OpenFoamFiles, TheWrittenTimesAreNamedAsTheWriteTimes) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  Scene s;
  s.cells = 4;
  s.courant = 0.8;
  s.scales.mach = 0.5;
  s.endTime = 60;
  s.writeInterval = 10;
  writeCase(dir, s, false);
  ASSERT_EQ(foam(dir, "sonicLiquidFoam", "solver"), 0) << log(dir, "solver");
  EXPECT_EQ(log(dir, "solver").find("Increased the timePrecision"), std::string::npos)
      << log(dir, "solver");
  std::vector<std::string> names;
  for (const TimeDir& t : listTimes(dir)) names.push_back(t.name);
  EXPECT_EQ(names, (std::vector<std::string>{"0", "10", "20", "30", "40", "50", "60"}));
  const std::string time = readFile(dir + "/60/uniform/time");
  const auto at = time.find("\nvalue");
  ASSERT_NE(at, std::string::npos) << time;
  const double solved = std::stod(time.substr(time.find_first_of("0123456789", at)));
  EXPECT_NE(solved, 60.0) << "the sum of deltaT no longer carries round-off: pick another case";
  EXPECT_TRUE(sameTime(solved, 60.0)) << solved;
  std::ostringstream out;
  const run::Measured m = run::runner("openfoam", "test").measure(dir, {}, out);
  ASSERT_EQ(m.times.size(), 7u) << out.str();
  for (std::size_t k = 0; k < m.times.size(); ++k) {
    EXPECT_EQ(m.times[k].timeName, names[k]);
    EXPECT_EQ(m.times[k].time, 10.0 * static_cast<double>(k));
  }
}

// A classic start rings at the acoustic modes the theory predicts: the strongest peak of the
// centre error's spectrum within the resolution 1/T of one (measured 29.0 against 28.3 and 31.6).
TEST(OpenFoamFiles, AClassicStartsCentreErrorRingsAtAPredictedAcousticMode) {
  TempDir tmp;
  const std::string dir = tmp / "c";
  Scene s;
  s.cells = 32;
  s.initialState = analytic::InitialState::Classic;
  s.scales.reynolds = std::numeric_limits<double>::infinity();
  s.endTime = 0.3;
  s.writeInterval = 0.1;
  writeCase(dir, s, false);
  ASSERT_EQ(foam(dir, "sonicLiquidFoam", "solver"), 0) << log(dir, "solver");
  std::ostringstream out;
  const run::Runner& openfoam = run::runner("openfoam", "test");
  const run::Measured m = openfoam.measure(dir, {}, out);
  ASSERT_TRUE(m.history);
  std::vector<double> t, e;
  for (const metrics::CentreRow& r : *m.history) {
    t.push_back(r.time);
    e.push_back(
        metrics::centreError(m.scene, metrics::AnalyticExact(s.solutionParameters()), r, false));
  }
  const auto peaks = metrics::spectrumPeaks(t, e);
  ASSERT_FALSE(peaks.empty());
  double nearest = 1e300;
  for (const auto& mode : metrics::acousticModes(s.scales.mach))
    nearest = std::min(nearest, std::abs(mode.frequency - peaks[0].frequency));
  EXPECT_LT(nearest, 1.0 / s.endTime) << peaks[0].frequency << " amplitude " << peaks[0].amplitude;
}

}  // namespace
}  // namespace wctgv::foam
