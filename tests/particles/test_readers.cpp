// The readers of other codes' particle files, on files those codes' own writers made
// (tests/particles/data/make-fixtures: VTK's writers, h5py, PySPH itself) and on the toolkit's
// own SPH output; and each bad input's exception type and message.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "particles/fields.hpp"
#include "particles/readers.hpp"
#include "particles/series.hpp"
#include "sph/output.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace wctgv;
using namespace wctgv::particles;
using wctgv::testing::expectError;
using wctgv::testing::TempDir;

const std::string data = WCTGV_PARTICLES_DATA_DIR;

// The fixtures' values (make-fixtures): particle i of 5.
double X(int i) { return 0.1 * i + 0.05; }
double Y(int i) { return 0.2 * i + 0.025; }
double Ux(int i) { return (i + 1) / 7.0; }
double Vy(int i) { return -(i + 2) / 9.0; }
double P(int i) { return 1.5 * i - 2; }
double Rho(int i) { return 1 + 0.01 * i; }

// `tol` relative: 0 for binary Float64 (the same bits), the writer's digits for text, float's
// epsilon for Float32.
void expectFixture(const Frame& f, double tol, bool time = true) {
  SCOPED_TRACE(f.source);
  ASSERT_EQ(f.count, 5u);
  if (time) {
    ASSERT_TRUE(f.time.has_value());
    EXPECT_DOUBLE_EQ(*f.time, 0.25);
  }
  const Resolved r = resolveFields(f);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(r.x[i], X(i), tol * std::abs(X(i)));
    EXPECT_NEAR(r.y[i], Y(i), tol * std::abs(Y(i)));
    EXPECT_NEAR(r.u[i], Ux(i), tol);
    EXPECT_NEAR(r.v[i], Vy(i), tol);
    EXPECT_NEAR(r.p[i], P(i), tol * 2);
    EXPECT_NEAR(r.rho[i], Rho(i), tol);
  }
}

std::string slurp(const std::string& file) { return readFile(file); }

TEST(ParticleFormat, ParsedNamedAndFromExtensions) {
  EXPECT_EQ(parseFormat("vtp", "--format"), Format::Vtp);
  EXPECT_EQ(parseFormat("pysph", "--format"), Format::Pysph);
  EXPECT_EQ(toString(Format::H5Part), "h5part");
  expectError<UsageError>([] { parseFormat("vtkhdf", "--format"); },
                          "--format: expected auto, csv, vtp, vtu, vtk, pvd, h5part, pysph, npz");
  expectError<UsageError>([] { parseFormat("vtkhdf", "--format"); }, "got 'vtkhdf'");
  EXPECT_EQ(formatOfFile("a/b.VTP"), Format::Vtp);
  EXPECT_EQ(formatOfFile("run_00010.hdf5"), Format::Pysph);
  EXPECT_EQ(formatOfFile("run.h5part"), Format::H5Part);
  EXPECT_EQ(formatOfFile("run.h5"), Format::H5Part);
  EXPECT_EQ(formatOfFile("PartFluid_0001.csv"), Format::Csv);
  EXPECT_EQ(formatOfFile("series.pvd"), Format::Pvd);
  EXPECT_EQ(formatOfFile("README"), Format::Auto);
}

TEST(VtkXmlReader, EveryEncodingVtkWritesReadsBackTheSameBits) {
  for (const char* name :
       {"binary.vtp", "binary-zlib.vtp", "appended-raw.vtp", "appended-raw-zlib-uint32.vtp",
        "appended-base64.vtp", "appended-base64-zlib.vtp", "appended-raw-bigendian.vtp",
        "appended-raw.vtu", "binary-zlib.vtu"}) {
    const Frame f = readFrame(data + "/" + name, Format::Auto);
    expectFixture(f, 0.0);
    ASSERT_EQ(f.arrays.at("Points").components, 3);
    ASSERT_EQ(f.arrays.at("U").components, 3);
    EXPECT_EQ(f.arrays.at("id").values[4], 14.0) << name;  // Int32
  }
}

TEST(VtkXmlReader, AsciiAndFloat32ToTheirPrecision) {
  expectFixture(readFrame(data + "/ascii.vtp", Format::Vtp), 1e-10);
  expectFixture(readFrame(data + "/float32.vtp", Format::Vtp), 2e-7);
}

TEST(VtkXmlReader, TheToolkitsOwnSphOutputReadsBack) {
  TempDir tmp;
  sph::Particles p;
  for (int i = 0; i < 7; ++i) {
    p.x.push_back(0.1 * i + 0.01);
    p.y.push_back(1.0 - 0.1 * i);
    p.u.push_back(std::sin(i));
    p.v.push_back(-std::cos(i));
    p.rho.push_back(1.0 + 1e-3 * i);
    p.m.push_back(0.02);
  }
  Scales s;
  s.length = 2.0;
  s.velocity = 3.0;
  s.density = 1000.0;
  sph::writeParticles(tmp / "0.5", p, s, 0.25);
  sph::writeSeries(tmp.path(), {{s.toTime(0.25), "0.5"}});
  const auto series = findSeries(tmp / "particles.pvd");
  ASSERT_EQ(series.size(), 1u);
  EXPECT_EQ(series[0].format, Format::Vtp);
  ASSERT_TRUE(series[0].time.has_value());
  EXPECT_NEAR(*series[0].time, s.toTime(0.25), 1e-12);  // the .pvd's %.12g
  const Frame f = readEntry(series[0]);
  ASSERT_EQ(f.count, 7u);
  const Resolved r = resolveFields(f);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(r.x[i], s.toLength(p.x[i]));
    EXPECT_EQ(r.y[i], s.toLength(p.y[i]));
    EXPECT_EQ(r.u[i], s.toVelocity(p.u[i]));
    EXPECT_EQ(r.v[i], s.toVelocity(p.v[i]));
    EXPECT_EQ(r.rho[i], s.toDensity(p.rho[i]));
    EXPECT_EQ(r.p[i], s.toPressure(s.pressureOfDensity(p.rho[i])));
  }
}

TEST(LegacyVtkReader, AsciiBinaryAndVersion51) {
  // VTK's legacy ascii writer keeps 11 significant digits.
  expectFixture(readFrame(data + "/ascii.vtk", Format::Auto), 1e-10);
  expectFixture(readFrame(data + "/ascii-5.1.vtk", Format::Auto), 1e-10);
  expectFixture(readFrame(data + "/binary.vtk", Format::Auto), 0.0);
  expectFixture(readFrame(data + "/binary-5.1.vtk", Format::Auto), 0.0);
  const Frame g = readFrame(data + "/grid.vtk", Format::Vtk);  // UNSTRUCTURED_GRID
  expectFixture(g, 0.0);
  EXPECT_EQ(g.arrays.at("id").values[0], 10.0);
}

TEST(CsvReader, PlainAndDualSphysics) {
  const Frame plain = readFrame(data + "/plain.csv", Format::Auto);
  expectFixture(plain, 0.0, false);
  EXPECT_FALSE(plain.time.has_value());
  const Frame d = readFrame(data + "/dualsphysics.csv", Format::Csv);
  expectFixture(d, 0.0);  // Pos.x, Vel.x, Press, Rhop by their names without units
  EXPECT_EQ(d.arrays.count("Vel.x [m/s]"), 0u);
  EXPECT_EQ(d.arrays.at("Idp").values[2], 12.0);
}

TEST(CsvReader, SpacesCrlfPlusSignsAndCommentsAreRead) {
  const Frame f = readCsv("# written by hand\r\n x , y ,u,v, p\r\n+1, 2 ,3e-1,-4,5\r\n\r\n6,7,8,9,1e3\r\n",
                          "hand.csv");
  ASSERT_EQ(f.count, 2u);
  EXPECT_EQ(f.arrays.at("x").values, (std::vector<double>{1, 6}));
  EXPECT_EQ(f.arrays.at("u").values, (std::vector<double>{0.3, 8}));
  EXPECT_EQ(f.arrays.at("p").values, (std::vector<double>{5, 1000}));
}

TEST(PvdSeries, EntriesInTimeOrderRelativeToThePvd) {
  const auto s = findSeries(data + "/series.pvd", Format::Auto);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].file, data + "/series/a.vtp");
  EXPECT_EQ(*s[0].time, 0.25);
  EXPECT_EQ(s[1].file, data + "/series/b.vtp");
  EXPECT_EQ(*s[1].time, 0.5);
  // The .pvd's timestep, not the file's TimeValue (0.25 in both).
  EXPECT_EQ(*readEntry(s[1]).time, 0.5);
  expectFixture(readEntry(s[0]), 0.0);
}

TEST(H5PartReader, OneEntryPerStepWithItsTime) {
  const auto s = findSeries(data + "/steps.h5part");
  ASSERT_EQ(s.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(*s[k].step, k);
    EXPECT_EQ(*s[k].time, 0.25 * k);
  }
  const Frame f = readEntry(s[1]);
  EXPECT_EQ(f.source, data + "/steps.h5part:Step#1");
  ASSERT_EQ(f.count, 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(f.arrays.at("u").values[i], 2 * Ux(i));
    EXPECT_EQ(f.arrays.at("x").values[i], X(i));
    EXPECT_EQ(f.arrays.at("rho").values[i], static_cast<double>(static_cast<float>(Rho(i))));
    EXPECT_EQ(f.arrays.at("id").values[i], 10 + i);  // int64, gzip-compressed
  }
  expectError<InputError>([] { readFrame(data + "/steps.h5part", Format::Auto); },
                          "steps.h5part: 3 steps (Step#k groups): read it as a series");
}

// The directory exactly as PySPH 1.0b1 left it (taylor_green, --nx 10): the two output files,
// its .info, .log, profile_info.csv and results.npz; the values checked here were read with h5py.
TEST(PysphReader, ItsOutputDirectoryAsASeries) {
  const auto s = findSeries(data + "/pysph");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].file, data + "/pysph/taylor_green_00000.hdf5");
  EXPECT_EQ(*s[0].step, 0);
  EXPECT_EQ(*s[1].step, 9);
  EXPECT_EQ(s[1].format, Format::Pysph);
  const Frame f0 = readEntry(s[0]);
  EXPECT_EQ(*f0.time, 0.0);
  const Frame f = readEntry(s[1]);
  EXPECT_EQ(*f.time, 0.02);
  ASSERT_EQ(f.count, 100u);
  EXPECT_EQ(f.arrays.count("uhat"), 0u);  // not stored: an empty dataset
  const Resolved r = resolveFields(f);
  EXPECT_EQ(r.x[17], 0.7500000000000002);
  EXPECT_EQ(r.y[17], 0.13821066540209964);
  EXPECT_EQ(r.u[0], -0.3036197530689015);
  EXPECT_EQ(r.v[17], -0.6044471268634835);
  EXPECT_EQ(r.p[0], -0.6675077868348978);
  EXPECT_EQ(r.rho[17], 1.005301172822578);
  EXPECT_EQ(r.mass[0], 0.010000000000000002);
  EXPECT_EQ(r.h[0], 0.1);
  EXPECT_TRUE(r.volume.empty());  // PySPH's V is a number density, not a volume
  EXPECT_EQ(f.arrays.at("gid").values[99], 4294967295.0);  // uint32, PySPH's "unset" in serial
  expectError<InputError>([] { readPysph(data + "/pysph/taylor_green_00009.hdf5", "solid"); },
                          "taylor_green_00009.hdf5: no particle array 'solid' (the file has fluid)");
  expectError<InputError>([] { readFrame(data + "/pysph/results.npz", Format::Auto); },
                          "results.npz: PySPH's .npz output (pickled Python objects) is not read");
}

TEST(Series, GlobsDirectoriesAndTheirErrors) {
  const auto g = findSeries(data + "/series/*.vtp");
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].file, data + "/series/a.vtp");
  TempDir tmp;
  // Numbered files without times: by the number in the name, not by the text (2 before 10).
  for (const char* n : {"out_10.csv", "out_2.csv", "out_1.csv"})
    writeFileAtomic(tmp / n, "x,y,u,v,p\n0,0,0,0,0\n");
  const auto c = findSeries(tmp.path());
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1].file, tmp / "out_2.csv");
  EXPECT_EQ(c[2].file, tmp / "out_10.csv");
  writeFileAtomic(tmp / "other.vtk", slurp(data + "/ascii.vtk"));
  expectError<UsageError>([&] { findSeries(tmp.path()); },
                          ": particle files of several formats (csv, vtk): give the format");
  EXPECT_EQ(findSeries(tmp.path(), Format::Vtk).size(), 1u);
  TempDir empty;
  writeFileAtomic(empty / "notes.txt", "nothing");
  expectError<InputError>([&] { findSeries(empty.path()); }, ": no particle files (.csv,");
  expectError<IoError>([&] { findSeries(empty / "missing.vtp"); },
                       "missing.vtp: no such file or directory");
  expectError<IoError>([&] { findSeries(empty / "*.vtp"); }, "*.vtp: no file matches the pattern");
}

TEST(Fields, TheUsersMapAndVectorComponents) {
  const FieldMap m = parseFieldMap("u=vx, v = speed[1],p=press", "--fields");
  EXPECT_EQ(m.names.at("v"), "speed[1]");
  Frame f;
  f.source = "f.csv";
  f.count = 2;
  f.arrays["Points"] = Array{3, {1, 2, 0, 3, 4, 0}};
  f.arrays["vx"] = Array{1, {5, 6}};
  f.arrays["speed"] = Array{2, {0, 7, 0, 8}};
  f.arrays["press"] = Array{1, {9, 10}};
  const Resolved r = resolveFields(f, m);
  EXPECT_EQ(r.x, (std::vector<double>{1, 3}));
  EXPECT_EQ(r.y, (std::vector<double>{2, 4}));
  EXPECT_EQ(r.u, (std::vector<double>{5, 6}));
  EXPECT_EQ(r.v, (std::vector<double>{7, 8}));
  EXPECT_EQ(r.p, (std::vector<double>{9, 10}));
  EXPECT_TRUE(r.rho.empty());
  expectError<UsageError>([] { parseFieldMap("u=vx,q=Vel.x", "--fields"); },
                          "--fields: 'q' is not a field (expected x, y, u, v, p, rho, mass, "
                          "volume, h)");
  expectError<UsageError>([] { parseFieldMap("u", "--fields"); },
                          "--fields: 'u': expected NAME=THEIRS (as u=Vel.x)");
  expectError<UsageError>([] { parseFieldMap("u=a,u=b", "--fields"); }, "--fields: u given twice");
}

TEST(Fields, MissingNanWrongLengthAndWholeVectorAreInputErrors) {
  Frame f;
  f.source = "run/out_3.vtp";
  f.count = 3;
  f.arrays["Points"] = Array{3, {0, 0, 0, 1, 1, 0, 2, 2, 0}};
  f.arrays["U"] = Array{3, {0, 0, 0, 1, 1, 0, 2, 2, 0}};
  expectError<InputError>([&] { resolveFields(f); },
                          "run/out_3.vtp: no field for p or rho (looked for p, pressure, Press, "
                          "rho, density, Rhop, Rho; --fields p=NAME names it); the file has "
                          "Points(3), U(3)");
  f.arrays["p"] = Array{1, {0, NAN, 1}};
  expectError<InputError>([&] { resolveFields(f); }, "run/out_3.vtp: field p, particle 1: NaN");
  f.arrays["p"] = Array{1, {0, 1, -INFINITY}};
  expectError<InputError>([&] { resolveFields(f); }, "run/out_3.vtp: field p, particle 2: -Inf");
  f.arrays["p"] = Array{1, {0, 1}};
  expectError<InputError>([&] { resolveFields(f); },
                          "run/out_3.vtp: array 'p' (for p) has 2 values, expected 3 (one per "
                          "particle)");
  f.arrays["p"] = Array{1, {0, 1, 2}};
  expectError<InputError>([&] { resolveFields(f, parseFieldMap("u=U", "--fields")); },
                          "array 'U' (for u) has 3 components: name one (U[0], U.x)");
  expectError<InputError>([&] { resolveFields(f, parseFieldMap("u=Vel.x", "--fields")); },
                          "run/out_3.vtp: no array 'Vel.x' for u (--fields u=Vel.x); the file has");
  f.arrays.erase("U");
  expectError<InputError>([&] { resolveFields(f); },
                          "run/out_3.vtp: no field for u (looked for u, U[0], U:0, velocity[0], "
                          "Vel.x, vel[0]; --fields u=NAME names it)");
}

// ---- bad files: one line naming the file and what was expected ---------------------------

std::string fixture(const std::string& name) { return slurp(data + "/" + name); }

TEST(BadParticleFiles, VtkXml) {
  expectError<InputError>([] { readFrame(data + "/lz4.vtp", Format::Auto); },
                          "lz4.vtp:1: compressor 'vtkLZ4DataCompressor' is not read (only "
                          "vtkZLibDataCompressor)");
  const std::string raw = fixture("appended-raw.vtp");
  // Cut inside Points (the cell arrays after it are not read).
  expectError<InputError>([&] { readVtkXml(raw.substr(0, raw.size() - 200), "t.vtp"); },
                          "truncated: the data ends inside its values");
  std::string zlib = fixture("appended-raw-zlib-uint32.vtp");
  // Inside the first compressed block of Points: its offset, then 3 + 5 UInt32 header words.
  const std::size_t start = zlib.find('_', zlib.find("<AppendedData")) + 1;
  const std::size_t at = zlib.find("offset=\"", zlib.find("Name=\"Points\"")) + 8;
  const std::size_t points = start + std::stoul(zlib.substr(at, 12)) + 8 * 4;
  for (std::size_t k = points + 2; k < points + 8; ++k) zlib[k] = static_cast<char>(~zlib[k]);
  expectError<InputError>([&] { readVtkXml(zlib, "z.vtp"); }, "does not decompress to");
  std::string b64 = fixture("binary.vtp");
  b64[b64.find("format=\"binary\"") + 60] = '!';
  expectError<InputError>([&] { readVtkXml(b64, "b.vtp"); }, "'!' in base64 data");
  expectError<InputError>([] { readVtkXml("<VTKFile type=\"ImageData\">", "i.vti"); },
                          "i.vti:1: VTKFile type 'ImageData' is not read (expected PolyData or "
                          "UnstructuredGrid)");
  expectError<InputError>([] { readVtkXml("<?xml version=\"1.0\"?>\n<PolyData>", "n.vtp"); },
                          "n.vtp:2: expected <VTKFile>, found <PolyData>");
  expectError<InputError>([] { readVtkXml("hello", "h.vtp"); },
                          "h.vtp: no <VTKFile> element (not a VTK XML file)");
  std::string count = fixture("ascii.vtp");
  count.replace(count.find("NumberOfPoints=\"5\""), 18, "NumberOfPoints=\"6\"");
  expectError<InputError>([&] { readVtkXml(count, "c.vtp"); }, "c.vtp:");
  expectError<InputError>([&] { readVtkXml(count, "c.vtp"); }, "values, expected 18");
}

TEST(BadParticleFiles, LegacyVtk) {
  expectError<InputError>([] { readLegacyVtk("# vtk file\nt\nASCII\n", "a.vtk"); },
                          "a.vtk:1: expected '# vtk DataFile Version x.y', found '# vtk file'");
  expectError<InputError>(
      [] { readLegacyVtk("# vtk DataFile Version 3.0\nt\nTEXT\n", "a.vtk"); },
      "a.vtk:3: expected ASCII or BINARY, found 'TEXT'");
  const std::string bin = fixture("binary.vtk");
  const std::string cut = bin.substr(0, bin.find("POINTS 5 double") + 40);
  expectError<InputError>([&] { readLegacyVtk(cut, "b.vtk"); },
                          "b.vtk:11: truncated: 15 double values (120 bytes) expected, 24 bytes left");
  expectError<InputError>(
      [] {
        readLegacyVtk("# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 2 float\n"
                      "0 0 0 1 x 0\n",
                      "c.vtk");
      },
      "c.vtk:6: expected a number (value 5 of 6), found 'x'");
  expectError<InputError>(
      [] {
        readLegacyVtk("# vtk DataFile Version 3.0\nt\nASCII\nDATASET STRUCTURED_POINTS\n", "d.vtk");
      },
      "d.vtk:4: DATASET STRUCTURED_POINTS is not read (expected POLYDATA or UNSTRUCTURED_GRID)");
}

TEST(BadParticleFiles, Csv) {
  expectError<InputError>([] { readCsv("x,y\n1,2\n3\n", "a.csv"); },
                          "a.csv:3: expected 2 values (the header's columns), found 1");
  expectError<InputError>([] { readCsv("x,y\n1,2,3\n", "a.csv"); },
                          "a.csv:2: expected 2 values (the header's columns), found 3");
  expectError<InputError>([] { readCsv("x,y\n1,abc\n", "a.csv"); },
                          "a.csv:2: column 'y': expected a number, found 'abc'");
  expectError<InputError>([] { readCsv("x,y\n1.5q,2\n", "a.csv"); },
                          "a.csv:2: column 'x': expected a number, found '1.5q'");
  expectError<InputError>([] { readCsv("x,y\n1,2e\n", "a.csv"); },
                          "a.csv:2: column 'y': expected a number, found '2e'");
  expectError<InputError>([] { readCsv("1,2\n3,4\n", "a.csv"); },
                          "a.csv:1: expected a header line of column names, found the number '1'");
  expectError<InputError>([] { readCsv("x,x\n1,2\n", "a.csv"); }, "a.csv:1: column 'x' appears twice");
  expectError<InputError>([] { readCsv("x,y\n", "a.csv"); },
                          "a.csv: no particle rows after the header line");
  expectError<InputError>([] { readCsv("", "a.csv"); },
                          "a.csv: no header line (expected one line of column names)");
}

TEST(BadParticleFiles, Hdf5AndPvd) {
  TempDir tmp;
  writeFileAtomic(tmp / "x.hdf5", "not hdf5 at all");
  expectError<InputError>([&] { readFrame(tmp / "x.hdf5", Format::Auto); },
                          "x.hdf5: not an HDF5 file (or a damaged one)");
  expectError<IoError>([&] { readFrame(tmp / "y.hdf5", Format::Auto); },
                       "y.hdf5: cannot read (no such file)");
  writeFileAtomic(tmp / "tg_3.h5", slurp(data + "/pysph/taylor_green_00009.hdf5"));
  expectError<InputError>([&] { readFrame(tmp / "tg_3.h5", Format::Auto); },
                          "tg_3.h5: no Step#k group (not an H5Part file; its 'particles' group "
                          "is PySPH's: --format pysph)");
  EXPECT_EQ(readFrame(tmp / "tg_3.h5", Format::Pysph).count, 100u);
  expectError<InputError>([] { readPysph(data + "/steps.h5part"); },
                          "steps.h5part: no group 'particles' (not a PySPH output file)");
  expectError<InputError>(
      [] { readPvd("<VTKFile type=\"Collection\"><Collection>\n<DataSet timestep=\"x\" file=\"a.vtp\"/>", "s.pvd"); },
      "s.pvd:2: <DataSet timestep=\"x\">: expected a number");
  expectError<InputError>(
      [] { readPvd("<VTKFile type=\"Collection\"><Collection></Collection></VTKFile>", "s.pvd"); },
      "s.pvd: no <DataSet> in the collection");
  expectError<UsageError>([] { readFrame("notes.txt", Format::Auto); },
                          "notes.txt: the extension names no particle format");
}

}  // namespace
