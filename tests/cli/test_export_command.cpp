#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "analytic/wctgv_solution.hpp"
#include "cli/export.hpp"
#include "cli/init.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/scene_dict.hpp"
#include "particles/readers.hpp"
#include "sph/solution.hpp"
#include "support/expect_error.hpp"
#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::cli {
namespace {

namespace fs = std::filesystem;
using wctgv::testing::expectError;
using wctgv::testing::TempDir;

// A 16^2 case, as `wctgv init` writes it.
std::string makeCase(const TempDir& tmp) {
  InitOptions o;
  o.casePath = tmp / "c";
  o.cells = 16;
  o.endTime = 0.1;
  o.writeInterval = 0.05;
  std::ostringstream out, err;
  runInit(o, out, err);
  return o.casePath;
}

ExportOptions options(const std::string& casePath, const std::string& format) {
  ExportOptions o;
  o.casePath = casePath;
  o.format = format;
  return o;
}

std::string run(const ExportOptions& o) {
  std::ostringstream out;
  runExport(o, out);
  return out.str();
}

TEST(ExportCommand, WritesTheDefaultFileAndSaysWhat) {
  TempDir tmp;
  const std::string c = makeCase(tmp);
  const std::string line = run(options(c, "csv"));
  EXPECT_EQ(line.rfind("wrote " + c +
                           "/export/initial.csv: 16x16 particles, wc state, Ma 0.1, "
                           "dimensionless, t = 0, csv, ",
                       0),
            0u)
      << line;
  const std::string text = readFile(c + "/export/initial.csv");
  EXPECT_EQ(text.substr(0, text.find('\n')), "x,y,u,v,p,rho,mass,volume,h");
  // What the file holds, read back by the toolkit's own reader: the scene's initial state at each
  // particle (the analytic solution there, to the digits the file keeps), the masses rho dx^2.
  const particles::Frame f = particles::readFrame(c + "/export/initial.csv", particles::Format::Csv);
  ASSERT_EQ(f.count, 256u);
  const Scene scene = foam::readScene(c);
  const analytic::Solution exact(sph::solutionParameters(scene));
  const auto& col = [&](const char* name) { return f.arrays.at(name).values; };
  const auto x = col("x"), y = col("y"), u = col("u"), v = col("v"), p = col("p"), rho = col("rho"),
             mass = col("mass");
  double total = 0;
  for (std::size_t k = 0; k < f.count; ++k) {
    const auto e = exact.at(x[k], y[k], 0.0);
    EXPECT_NEAR(u[k], e.u, 1e-12) << k;
    EXPECT_NEAR(v[k], e.v, 1e-12) << k;
    EXPECT_NEAR(p[k], e.p, 1e-12) << k;
    EXPECT_NEAR(mass[k], rho[k] / 256.0, 1e-15) << k;
    total += mass[k];
  }
  EXPECT_NEAR(total, 1.0, 1e-3) << "the domain's mass, rho0 = 1 to O(Ma^2)";

  EXPECT_EQ(run(options(c, "h5part")).rfind("wrote " + c + "/export/initial.h5part: ", 0), 0u);
  EXPECT_EQ(run(options(c, "vtp")).rfind("wrote " + c + "/export/initial.vtp: ", 0), 0u);
  ExportOptions cells = options(c, "vti");
  cells.mesh = "average";
  cells.dimensional = true;
  EXPECT_EQ(run(cells).rfind("wrote " + c +
                                 "/export/initial-cells.vti: 16x16 cell averages, wc "
                                 "state, Ma 0.1, dimensional, t = 0, vti, ",
                             0),
            0u);
  // Nothing but the four files: the temporary files were renamed.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(c + "/export")) files += e.is_regular_file();
  EXPECT_EQ(files, 4u);
}

TEST(ExportCommand, FormatFromTheOutputsExtension) {
  TempDir tmp;
  const std::string c = makeCase(tmp);
  ExportOptions o = options(c, "");
  o.output = tmp / "p.h5part";
  o.perturb = 0.1;
  o.seed = 3;
  o.seedGiven = true;
  EXPECT_EQ(run(o).rfind("wrote " + tmp / "p.h5part" +
                             ": 16x16 particles perturbed by up to 0.1 dx (seed 3), wc state, Ma "
                             "0.1, dimensionless, t = 0, h5part, ",
                         0),
            0u);
  o.output = tmp / "p.dat";
  expectError<UsageError>([&] { run(o); },
                          "--format: required (csv, vtp, h5part or vti (cells)) where --output " +
                              tmp / "p.dat" + " does not say");
}

TEST(ExportCommand, RefusesAnExistingOutputWithoutForce) {
  TempDir tmp;
  const std::string c = makeCase(tmp);
  ExportOptions o = options(c, "csv");
  o.output = tmp / "x.csv";
  writeFileAtomic(o.output, "mine\n");
  expectError<UsageError>([&] { run(o); }, tmp / "x.csv: exists; pass --force to replace it");
  EXPECT_EQ(readFile(o.output), "mine\n");
  o.force = true;
  run(o);
  EXPECT_EQ(readFile(o.output).rfind("x,y,u,v,p,rho,mass,volume,h\n", 0), 0u);
}

TEST(ExportCommand, BadFlagsAreUsageErrorsAndLeaveNothing) {
  TempDir tmp;
  const std::string c = makeCase(tmp);
  expectError<UsageError>([&] { run(options(c, "xyz")); },
                          "--format: expected csv, vtp, h5part or vti (cells), got 'xyz'");
  expectError<UsageError>([&] { run(options(c, "vtu")); },
                          "--format: expected csv, vtp, h5part or vti (cells), got 'vtu'");
  ExportOptions other = options(c, "");
  other.output = tmp / "a.vtu";
  expectError<UsageError>([&] { run(other); },
                          "--output " + tmp / "a.vtu" +
                              ": export writes csv, vtp, h5part or vti (cells), not vtu; give "
                              "--format");
  expectError<UsageError>([&] { run(options(c, "vti")); },
                          "--format vti: holds cells; pass --mesh centre|average");
  ExportOptions o = options(c, "csv");
  o.perturb = 0.5;
  expectError<UsageError>([&] { run(o); }, "--perturb 0.5: expected a fraction of dx in [0, 0.5)");
  o.perturb = 0.0;
  o.seedGiven = true;
  expectError<UsageError>([&] { run(o); }, "--seed 1: only with --perturb F");
  o = options(c, "csv");
  o.mesh = "corner";
  expectError<UsageError>([&] { run(o); }, "--mesh");
  o.mesh = "centre";
  o.perturb = 0.1;
  expectError<UsageError>([&] { run(o); },
                          "--perturb: moves particles; it does not go with --mesh");
  EXPECT_FALSE(fs::exists(c + "/export"));
}

TEST(ExportCommand, AFailedWriteRemovesTheDirectoriesItMade) {
  TempDir tmp;
  const std::string c = makeCase(tmp);
  ExportOptions o = options(c, "vti");
  o.mesh = "centre";
  o.output = c + "/new/dir/a.vti";
  run(o);
  EXPECT_TRUE(fs::exists(o.output));
  // A name longer than the file system takes: the directories are made, the file is not.
  o.output = c + "/made/here/" + std::string(300, 'a') + ".vti";
  expectError<IoError>([&] { run(o); }, c + "/made/here/aaaa");
  EXPECT_FALSE(fs::exists(c + "/made"));
}

TEST(ExportCommand, ExitCodesFromTheExecutable) {
  TempDir tmp;
  const std::string c = makeCase(tmp);
  auto r = testing::runProcess(
      {WCTGV_EXECUTABLE, "export", c, "--format", "csv", "--perturb", "0.7"}, tmp.path());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err, "wctgv: error: --perturb 0.7: expected a fraction of dx in [0, 0.5)\n");
  r = testing::runProcess({WCTGV_EXECUTABLE, "export", tmp / "none", "--format", "csv"},
                          tmp.path());
  EXPECT_EQ(r.exitCode, 4) << r.err;
  r = testing::runProcess({WCTGV_EXECUTABLE, "export", c, "--format", "vtp"}, tmp.path());
  EXPECT_EQ(r.exitCode, 0) << r.err;
  r = testing::runProcess({WCTGV_EXECUTABLE, "export", c, "--format", "vtp"}, tmp.path());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err,
            "wctgv: error: " + c + "/export/initial.vtp: exists; pass --force to replace it\n");
}

}  // namespace
}  // namespace wctgv::cli
