// `wctgv errors --particles` as the run layer does it: another code's files measured against the
// scene of a case, every check made before anything is written.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "particles/initial_state.hpp"
#include "particles/writers.hpp"
#include "run/particle_files.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::run {
namespace {

using particles::Format;
using wctgv::testing::expectError;
using wctgv::testing::TempDir;

// A case of a 16^2 scene whose scales are not 1, so that dimensional files differ.
Scene sceneOf(bool dimensional) {
  Scene s;
  s.cells = 16;
  s.endTime = 0.2;
  s.writeInterval = 0.1;
  if (dimensional) {
    s.scales.length = 0.25;
    s.scales.velocity = 3.0;
    s.scales.density = 998.0;
    s.scales.pRef = 1.0e5;
  }
  return s;
}

std::string makeCase(const TempDir& tmp, const Scene& scene) {
  const std::string c = tmp / "c";
  foam::writeCase(c, scene, false);
  return c;
}

std::string exported(const TempDir& tmp, const Scene& scene, Format f, const std::string& ext,
                     bool dimensional) {
  particles::ExportOptions o;
  o.dimensional = dimensional;
  const std::string path = tmp / ("state." + ext);
  particles::writeFrame(path, f, particles::latticeState(scene, o));
  return path;
}

// The exported initial state measured at t = 0 is the exact solution to round-off, in every
// format, dimensionless and dimensional: the two ends of the external path agree.
TEST(ParticleFiles, TheExportedStateMeasuresExactlyInEveryFormat) {
  std::optional<double> ke;  // the lattice's quadrature error of the kinetic energy, the same in all
  for (const bool dimensional : {false, true}) {
    for (const auto& [f, ext] : std::vector<std::pair<Format, std::string>>{
             {Format::Csv, "csv"}, {Format::Vtp, "vtp"}, {Format::H5Part, "h5part"}}) {
      SCOPED_TRACE(ext + (dimensional ? " dimensional" : ""));
      TempDir tmp;
      const Scene scene = sceneOf(dimensional);
      const std::string c = makeCase(tmp, scene);
      const std::string file = exported(tmp, scene, f, ext, dimensional);
      ParticleFileOptions o;
      o.dimensional = dimensional;
      if (f == Format::Csv) o.times = {0.0};  // CSV carries no time
      std::ostringstream log;
      const Measured m = measureParticleFiles(c, file, o, log);
      ASSERT_EQ(m.times.size(), 1u);
      const auto& t = m.times[0];
      EXPECT_LE(t.U.l2, 1e-14);
      EXPECT_LE(t.p.l2, 1e-14);
      EXPECT_LE(t.rho.l2, 1e-14);
      EXPECT_LE(std::abs(t.pCentreRelError), 1e-13);
      if (!ke) ke = t.keRelError;
      EXPECT_NEAR(t.keRelError, *ke, 1e-14);
      EXPECT_TRUE(fs::exists(c + "/postProcessing/wctgv-particles/errors.csv"));
      EXPECT_TRUE(fs::exists(c + "/postProcessing/wctgv-particles/summary.json"));
      EXPECT_NE(log.str().find(c + ": external, 1 times from " + file), std::string::npos)
          << log.str();
    }
  }
}

// A CSV written by hand: the lattice's 16^2 particles, fields as given.
std::string csvOf(const Scene& scene, const std::function<void(std::ostream&, int)>& row) {
  std::ostringstream s;
  s << "x,y,u,v,p\n";
  for (int k = 0; k < scene.cells * scene.cells; ++k) row(s, k);
  return s.str();
}

void latticeRow(std::ostream& s, const Scene& scene, int k, double dx = 0.0) {
  const double h = 1.0 / scene.cells;
  s << (k % scene.cells + 0.5) * h + dx << "," << (k / scene.cells + 0.5) * h << ",0,0,0\n";
}

TEST(ParticleFiles, EachBadFileIsOneInputErrorAndNothingIsWritten) {
  TempDir tmp;
  const Scene scene = sceneOf(false);
  const std::string c = makeCase(tmp, scene);
  const std::string results = c + "/postProcessing/wctgv-particles";
  auto write = [&](const std::string& name, const std::string& text) {
    writeFileAtomic(tmp / name, text);
    return tmp / name;
  };
  const std::string good =
      write("good.csv", csvOf(scene, [&](std::ostream& s, int k) { latticeRow(s, scene, k); }));
  std::ostringstream log;
  ParticleFileOptions at0;
  at0.times = {0.0};

  expectError<InputError>([&] { measureParticleFiles(c, good, {}, log); },
                          good + ": no time in the file");
  ParticleFileOptions late;
  late.times = {0.5};
  expectError<InputError>([&] { measureParticleFiles(c, good, late, log); },
                          good + ": time 0.5 is outside the scene's run [0, 0.2]");
  const std::string few = write("few.csv", "x,y,u,v,p\n0.5,0.5,0,0,0\n");
  expectError<InputError>([&] { measureParticleFiles(c, few, at0, log); },
                          few + ": 1 particles, the scene's lattice has 256 (cells 16); "
                                "--allow-count measures");
  ParticleFileOptions counted = at0;
  counted.allowCount = true;
  EXPECT_EQ(measureParticleFiles(c, few, counted, log).times.size(), 1u);
  fs::remove_all(results);

  // Two files of one time: the series is refused before anything is measured.
  const std::string dir = tmp / "series";
  fs::create_directories(dir);
  fs::copy_file(good, dir + "/a_0.csv");
  fs::copy_file(good, dir + "/a_1.csv");
  ParticleFileOptions twice;
  twice.times = {0.1, 0.1};
  expectError<InputError>([&] { measureParticleFiles(c, dir, twice, log); },
                          dir + "/a_1.csv: time 0.1 again (also " + dir + "/a_0.csv)");
  ParticleFileOptions three;
  three.times = {0.0, 0.1, 0.2};
  expectError<UsageError>([&] { measureParticleFiles(c, dir, three, log); },
                          "--times: 3 time(s) for 2 file(s) in " + dir);
  EXPECT_FALSE(fs::exists(results));
}

TEST(ParticleFiles, PositionsOutsideTheDomainAreWrappedAndSaid) {
  TempDir tmp;
  const Scene scene = sceneOf(false);
  const std::string c = makeCase(tmp, scene);
  // Every particle moved by one period in x: the same lattice.
  const std::string shifted = tmp / "shifted.csv";
  writeFileAtomic(shifted, csvOf(scene, [&](std::ostream& s, int k) { latticeRow(s, scene, k, 1.0); }));
  const std::string plain = tmp / "plain.csv";
  writeFileAtomic(plain, csvOf(scene, [&](std::ostream& s, int k) { latticeRow(s, scene, k); }));
  ParticleFileOptions o;
  o.times = {0.0};
  std::ostringstream log, quiet;
  const double a = measureParticleFiles(c, shifted, o, log).times[0].U.l2;
  const double b = measureParticleFiles(c, plain, o, quiet).times[0].U.l2;
  EXPECT_NEAR(a, b, 1e-14);
  EXPECT_NE(log.str().find("wctgv: warning: " + shifted +
                           ": 256 particle(s) outside the domain [0, 1)^2, wrapped onto the torus"),
            std::string::npos)
      << log.str();
  EXPECT_EQ(quiet.str().find("warning"), std::string::npos);
}

}  // namespace
}  // namespace wctgv::run
