// The exported initial state (particles/initial_state.hpp) and the files it is written as
// (particles/writers.hpp), each read back by an independent route: strtod for CSV, HDF5's C API
// for H5Part, the appended blocks decoded here for VTK.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "particles/fields.hpp"
#include "particles/initial_state.hpp"
#include "particles/readers.hpp"
#include "particles/writers.hpp"
#include "sph/solver.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"
#include "sph/solution.hpp"

namespace wctgv::particles {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

Scene smallScene(analytic::InitialState state = analytic::InitialState::WeaklyCompressible,
                 double reynolds = 100.0) {
  Scene s;
  s.cells = 16;
  s.scales.mach = 0.1;
  s.scales.reynolds = reynolds;
  s.initialState = state;
  return s;
}

const std::vector<double>& values(const Frame& f, const std::string& name) {
  return f.arrays.at(name).values;
}

// The shortest distance on the unit torus.
double periodic(double d) {
  return d - std::round(d);
}

// An array of a VTK XML file with raw appended data: its offset in the DataArray tag, then a
// UInt64 byte count and the little-endian values after the '_' that opens <AppendedData>.
template <class T = double>
std::vector<T> appendedArray(const std::string& xml, const std::string& name) {
  const auto tag = xml.find("Name=\"" + name + "\"");
  if (tag == std::string::npos) return {};
  const auto off = xml.find("offset=\"", tag);
  const std::size_t offset = std::strtoull(xml.c_str() + off + 8, nullptr, 10);
  const std::size_t base = xml.find("<AppendedData encoding=\"raw\">\n_") + 31;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, xml.data() + base + offset, sizeof bytes);
  std::vector<T> out(bytes / sizeof(T));
  std::memcpy(out.data(), xml.data() + base + offset + sizeof bytes, bytes);
  return out;
}

TEST(InitialState, LatticeIsTheSphSolversStartToTheBit) {
  for (const auto state :
       {analytic::InitialState::WeaklyCompressible, analytic::InitialState::Classic})
    for (const double re : {100.0, std::numeric_limits<double>::infinity()}) {
      const Scene scene = smallScene(state, re);
      const sph::Solver solver(scene);
      const sph::Particles& p = solver.particles();
      const Frame f = latticeState(scene, {});
      ASSERT_EQ(f.count, p.size());
      ASSERT_EQ(f.count, 256u);
      for (std::size_t i = 0; i < f.count; ++i) {
        EXPECT_EQ(values(f, "x")[i], p.x[i]) << i;
        EXPECT_EQ(values(f, "y")[i], p.y[i]) << i;
        EXPECT_EQ(values(f, "u")[i], p.u[i]) << i;
        EXPECT_EQ(values(f, "v")[i], p.v[i]) << i;
        EXPECT_EQ(values(f, "rho")[i], p.rho[i]) << i;
        EXPECT_EQ(values(f, "mass")[i], p.m[i]) << i;
        EXPECT_EQ(values(f, "h")[i], solver.smoothingLength());
        // The solver's state equation on the same rho: (rho - 1)/eps loses the bits of rho - 1,
        // 1e-16 / eps = 1e-14.
        EXPECT_NEAR(values(f, "p")[i], scene.scales.pressureOfDensity(p.rho[i]), 2e-14) << i;
        // V = m / rho is the cell's area to an ulp.
        EXPECT_NEAR(values(f, "volume")[i], 1.0 / 256, 1.0 / 256 * 2.3e-16) << i;
      }
      EXPECT_EQ(*f.time, 0.0);
    }
}

TEST(InitialState, LatticeValuesAreTheAnalyticSolution) {
  const Scene scene = smallScene();
  const Frame f = latticeState(scene, {});
  const analytic::Solution exact(sph::solutionParameters(scene));
  for (std::size_t i = 0; i < f.count; ++i) {
    const auto e = exact.at(values(f, "x")[i], values(f, "y")[i], 0.0);
    EXPECT_NEAR(values(f, "u")[i], e.u, 1e-15) << i;
    EXPECT_NEAR(values(f, "v")[i], e.v, 1e-15) << i;
    EXPECT_NEAR(values(f, "p")[i], e.p, 1e-15) << i;
    EXPECT_NEAR(values(f, "rho")[i], e.rho, 1e-15) << i;
  }
}

TEST(InitialState, DimensionalThroughTheScenesScales) {
  Scene scene = smallScene();
  scene.scales.length = 2.0;
  scene.scales.velocity = 3.0;
  scene.scales.density = 1000.0;
  scene.scales.pRef = 1e5;
  const Frame a = latticeState(scene, {});
  ExportOptions o;
  o.dimensional = true;
  const Frame d = latticeState(scene, o);
  const Scales& s = scene.scales;
  for (std::size_t i = 0; i < a.count; ++i) {
    EXPECT_EQ(values(d, "x")[i], 2.0 * values(a, "x")[i]);
    EXPECT_EQ(values(d, "y")[i], 2.0 * values(a, "y")[i]);
    EXPECT_EQ(values(d, "u")[i], 3.0 * values(a, "u")[i]);
    EXPECT_EQ(values(d, "v")[i], 3.0 * values(a, "v")[i]);
    EXPECT_DOUBLE_EQ(values(d, "p")[i], 1e5 + 9000.0 * values(a, "p")[i]);
    EXPECT_DOUBLE_EQ(values(d, "rho")[i], 1000.0 * values(a, "rho")[i]);
    EXPECT_DOUBLE_EQ(values(d, "mass")[i], 4000.0 * values(a, "mass")[i]);
    EXPECT_DOUBLE_EQ(values(d, "volume")[i], 4.0 * values(a, "volume")[i]);
    EXPECT_EQ(values(d, "h")[i], 2.0 * values(a, "h")[i]);
    // The state equation in the scene's units: p - p_ref = c0^2 (rho - rho0).
    const double c0 = s.soundSpeed();
    EXPECT_NEAR(values(d, "p")[i] - 1e5, c0 * c0 * (values(d, "rho")[i] - 1000.0), 1e-6);
  }
  // The total mass is rho0 L^2 (1 + O(eps^2)): the mean of p over the lattice is O(eps).
  double mass = 0.0;
  for (double m : values(d, "mass")) mass += m;
  EXPECT_NEAR(mass / 4000.0, 1.0, 1e-3);
}

TEST(InitialState, PerturbedWithinFdxDeterministicPerSeed) {
  const Scene scene = smallScene();
  const double dx = 1.0 / 16;
  ExportOptions o;
  o.perturb = 0.3;
  o.seed = 7;
  const Frame lattice = latticeState(scene, {});
  const Frame a = latticeState(scene, o), b = latticeState(scene, o);
  o.seed = 8;
  const Frame c = latticeState(scene, o);
  const analytic::Solution exact(sph::solutionParameters(scene));
  double largest = 0.0;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.count; ++i) {
    const double x = values(a, "x")[i], y = values(a, "y")[i];
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
    EXPECT_GE(y, 0.0);
    EXPECT_LT(y, 1.0);
    const double ox = periodic(x - values(lattice, "x")[i]);
    const double oy = periodic(y - values(lattice, "y")[i]);
    EXPECT_LE(std::abs(ox), 0.3 * dx * (1 + 1e-12)) << i;
    EXPECT_LE(std::abs(oy), 0.3 * dx * (1 + 1e-12)) << i;
    largest = std::max({largest, std::abs(ox), std::abs(oy)});
    for (const char* n : {"x", "y", "u", "v", "p", "rho", "mass"})
      EXPECT_EQ(values(a, n)[i], values(b, n)[i]) << n << " " << i;
    differ += values(a, "x")[i] != values(c, "x")[i];
    const auto e = exact.at(x, y, 0.0);
    EXPECT_NEAR(values(a, "u")[i], e.u, 1e-15);
    EXPECT_NEAR(values(a, "v")[i], e.v, 1e-15);
    EXPECT_NEAR(values(a, "p")[i], e.p, 1e-15);
    EXPECT_NEAR(values(a, "rho")[i], e.rho, 1e-15);
    EXPECT_EQ(values(a, "mass")[i], values(a, "rho")[i] * dx * dx);
  }
  // 512 uniform draws in [-0.3, 0.3) dx: the largest is above 0.29 dx but for a chance of 1e-7.
  EXPECT_GT(largest, 0.29 * dx);
  EXPECT_EQ(differ, a.count);
}

TEST(InitialState, PerturbationOutOfRangeIsAUsageError) {
  ExportOptions o;
  for (const double f : {0.5, -0.1, std::nan("")}) {
    o.perturb = f;
    expectError<UsageError>([&] { latticeState(smallScene(), o); },
                            "expected a fraction of dx in [0, 0.5)");
  }
  o.perturb = 0.5;
  expectError<UsageError>([&] { latticeState(smallScene(), o); }, "--perturb 0.5: ");
}

TEST(InitialState, ClassicDiffersFromWcByOrderMachSquared) {
  // Inviscid at t = 0 the two differ by eps U3 in u and eps P4 in p (analytic/wctgv_solution.hpp):
  // linear in eps, so 4x from Ma 0.1 to 0.2; |P4| reaches 0.115 (X = 0, Y = pi/2), |U3| 0.125.
  auto largestDifference = [](double mach, const char* field) {
    Scene wc = smallScene(analytic::InitialState::WeaklyCompressible,
                          std::numeric_limits<double>::infinity());
    wc.scales.mach = mach;
    Scene classic = wc;
    classic.initialState = analytic::InitialState::Classic;
    const Frame a = latticeState(wc, {}), b = latticeState(classic, {});
    double d = 0.0;
    for (std::size_t i = 0; i < a.count; ++i)
      d = std::max(d, std::abs(values(a, field)[i] - values(b, field)[i]));
    return d;
  };
  const double p1 = largestDifference(0.1, "p"), p2 = largestDifference(0.2, "p");
  EXPECT_GT(p1, 0.05 * 0.01);
  EXPECT_LT(p1, 0.14 * 0.01);
  EXPECT_NEAR(p2 / p1, 4.0, 1e-9);
  const double u1 = largestDifference(0.1, "u"), u2 = largestDifference(0.2, "u");
  EXPECT_GT(u1, 0.01 * 0.01);
  EXPECT_LT(u1, 0.13 * 0.01);
  EXPECT_NEAR(u2 / u1, 4.0, 1e-9);
}

TEST(InitialState, MeshIsTheCasesInitialFieldsAndTheExactAverages) {
  Scene scene = smallScene();
  scene.scales.velocity = 2.0;
  scene.scales.pRef = 10.0;
  for (const CellValue value : {CellValue::Average, CellValue::Centre}) {
    scene.cellValue = value;
    const Frame f = meshState(scene, value, true);
    // What `wctgv init` writes into 0/U and 0/p, to the bit.
    const auto fields = foam::initialFields(scene);
    ASSERT_EQ(f.count, 256u);
    for (std::size_t c = 0; c < f.count; ++c) {
      EXPECT_EQ(values(f, "u")[c], fields[0].values[3 * c]) << c;
      EXPECT_EQ(values(f, "v")[c], fields[0].values[3 * c + 1]) << c;
      EXPECT_EQ(values(f, "p")[c], fields[1].values[c]) << c;
    }
    const analytic::Solution exact(scene.solutionParameters());
    const Frame g = meshState(scene, value, false);
    const double dx = 1.0 / 16, w = value == CellValue::Average ? dx : 0.0;
    for (std::size_t j = 0; j < 16; ++j)
      for (std::size_t i = 0; i < 16; ++i) {
        const std::size_t c = j * 16 + i;
        const double x = (static_cast<double>(i) + 0.5) * dx;
        const double y = (static_cast<double>(j) + 0.5) * dx;
        EXPECT_EQ(values(g, "x")[c], x);
        EXPECT_EQ(values(g, "y")[c], y);
        const auto e = exact.cellAverage(x, y, w, w, 0.0);
        EXPECT_NEAR(values(g, "u")[c], e.u, 1e-15);
        EXPECT_NEAR(values(g, "p")[c], e.p, 1e-15);
        EXPECT_NEAR(values(g, "rho")[c], e.rho, 1e-15);
        EXPECT_EQ(values(g, "volume")[c], dx * dx);
        EXPECT_EQ(values(g, "mass")[c], values(g, "rho")[c] * dx * dx);
        EXPECT_EQ(values(g, "h")[c], dx);
      }
  }
  // Averaging damps mode m by sinc(m pi dx): the centre values overshoot the averages.
  const Frame avg = meshState(scene, CellValue::Average, false);
  const Frame ctr = meshState(scene, CellValue::Centre, false);
  const double s = std::sin(M_PI / 16) / (M_PI / 16);
  EXPECT_NEAR(values(avg, "u")[0] / values(ctr, "u")[0], s * s, 1e-2);
}

TEST(Writers, CsvHasOneHeaderLineAndReadsBackToTheBit) {
  TempDir tmp;
  const Frame f = latticeState(smallScene(), {});
  writeFrame(tmp / "a.csv", Format::Csv, f);
  std::istringstream in(readFile(tmp / "a.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,u,v,p,rho,mass,volume,h");
  const char* names[] = {"x", "y", "u", "v", "p", "rho", "mass", "volume", "h"};
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    const char* c = line.c_str();
    for (std::size_t k = 0; k < 9; ++k) {
      char* end = nullptr;
      EXPECT_EQ(std::strtod(c, &end), values(f, names[k])[rows]) << names[k] << " " << rows;
      c = end + 1;
      EXPECT_EQ(*end, k + 1 < 9 ? ',' : '\0');
    }
    ++rows;
  }
  EXPECT_EQ(rows, f.count);
}

TEST(Writers, H5PartReadBackWithHdf5) {
  TempDir tmp;
  ExportOptions o;
  o.dimensional = true;
  o.perturb = 0.2;
  const Frame f = latticeState(smallScene(), o);
  writeFrame(tmp / "a.h5part", Format::H5Part, f);
  const hid_t file = H5Fopen((tmp / "a.h5part").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const hid_t group = H5Gopen2(file, "Step#0", H5P_DEFAULT);
  ASSERT_GE(group, 0);
  double time = -1.0;
  const hid_t attr = H5Aopen(group, "TimeValue", H5P_DEFAULT);
  ASSERT_GE(attr, 0);
  EXPECT_GE(H5Aread(attr, H5T_NATIVE_DOUBLE, &time), 0);
  H5Aclose(attr);
  EXPECT_EQ(time, 0.0);
  hsize_t members = 0;
  H5Gget_num_objs(group, &members);
  EXPECT_EQ(members, 11u);
  for (const char* n : {"x", "y", "z", "u", "v", "w", "p", "rho", "mass", "volume", "h"}) {
    const hid_t set = H5Dopen2(group, n, H5P_DEFAULT);
    ASSERT_GE(set, 0) << n;
    const hid_t space = H5Dget_space(set);
    hsize_t dims[1] = {0};
    EXPECT_EQ(H5Sget_simple_extent_ndims(space), 1);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    EXPECT_EQ(dims[0], f.count);
    const hid_t type = H5Dget_type(set);
    EXPECT_GT(H5Tequal(type, H5T_IEEE_F64LE), 0) << n;
    std::vector<double> v(f.count);
    EXPECT_GE(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
    const bool zero = std::string(n) == "z" || std::string(n) == "w";
    for (std::size_t i = 0; i < f.count; ++i)
      EXPECT_EQ(v[i], zero ? 0.0 : values(f, n)[i]) << n << " " << i;
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(set);
  }
  H5Gclose(group);
  H5Fclose(file);
}

TEST(Writers, VtpHasPointsUScalarsAndTime) {
  TempDir tmp;
  const Frame f = latticeState(smallScene(), {});
  writeFrame(tmp / "a.vtp", Format::Vtp, f);
  const std::string xml = readFile(tmp / "a.vtp");
  EXPECT_EQ(xml.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
                      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n"
                      "<FieldData>\n",
                      0),
            0u);
  EXPECT_NE(xml.find("<Piece NumberOfPoints=\"256\" NumberOfVerts=\"256\">"), std::string::npos);
  EXPECT_EQ(appendedArray(xml, "TimeValue"), std::vector<double>{0.0});
  const auto points = appendedArray(xml, "Points"), U = appendedArray(xml, "U");
  ASSERT_EQ(points.size(), 3 * f.count);
  ASSERT_EQ(U.size(), 3 * f.count);
  for (std::size_t i = 0; i < f.count; ++i) {
    EXPECT_EQ(points[3 * i], values(f, "x")[i]);
    EXPECT_EQ(points[3 * i + 1], values(f, "y")[i]);
    EXPECT_EQ(points[3 * i + 2], 0.0);
    EXPECT_EQ(U[3 * i], values(f, "u")[i]);
    EXPECT_EQ(U[3 * i + 1], values(f, "v")[i]);
    EXPECT_EQ(U[3 * i + 2], 0.0);
  }
  for (const char* n : {"u", "v", "p", "rho", "mass", "volume", "h"})
    EXPECT_EQ(appendedArray(xml, n), values(f, n)) << n;
  const auto offsets = appendedArray<std::int64_t>(xml, "offsets");
  ASSERT_EQ(offsets.size(), f.count);
  EXPECT_EQ(offsets.back(), 256);
  const std::string tail = "\n</AppendedData>\n</VTKFile>\n";
  EXPECT_EQ(xml.substr(xml.size() - tail.size()), tail);
}

TEST(Writers, RoundTripThroughTheReadersToTheBit) {
  TempDir tmp;
  ExportOptions o;
  o.dimensional = true;
  o.perturb = 0.4;
  Scene scene = smallScene();
  scene.scales.length = 3.0;
  scene.scales.pRef = 1e5;
  const Frame f = latticeState(scene, o);
  for (const Format format : {Format::Csv, Format::Vtp, Format::H5Part}) {
    const std::string path = tmp / ("a." + toString(format));
    writeFrame(path, format, f);
    const Frame back = readFrame(path, Format::Auto);
    EXPECT_EQ(back.count, f.count) << path;
    if (format != Format::Csv) {
      ASSERT_TRUE(back.time.has_value()) << path;
      EXPECT_EQ(*back.time, 0.0) << path;
    }
    const Resolved r = resolveFields(back);
    const std::vector<std::pair<const char*, const std::vector<double>*>> fields{
        {"x", &r.x},     {"y", &r.y},       {"u", &r.u},           {"v", &r.v}, {"p", &r.p},
        {"rho", &r.rho}, {"mass", &r.mass}, {"volume", &r.volume}, {"h", &r.h}};
    for (const auto& [name, got] : fields) EXPECT_EQ(*got, values(f, name)) << path << " " << name;
  }
}

TEST(Writers, VtiIsTheImageOfTheCells) {
  TempDir tmp;
  Scene scene = smallScene();
  scene.scales.length = 0.5;
  const Frame f = meshState(scene, CellValue::Average, true);
  writeFrame(tmp / "a.vti", Format::Vti, f);
  const std::string xml = readFile(tmp / "a.vti");
  EXPECT_NE(xml.find("<ImageData WholeExtent=\"0 16 0 16 0 0\" Origin=\"0 0 0\" "
                     "Spacing=\"0.03125 0.03125 0.03125\">\n<FieldData>\n"),
            std::string::npos);
  EXPECT_NE(xml.find("<Piece Extent=\"0 16 0 16 0 0\">\n<CellData Scalars=\"p\" Vectors=\"U\">"),
            std::string::npos);
  EXPECT_EQ(xml.find("Name=\"x\""), std::string::npos);
  EXPECT_EQ(appendedArray(xml, "p"), values(f, "p"));
  EXPECT_EQ(appendedArray(xml, "rho"), values(f, "rho"));
  EXPECT_EQ(appendedArray(xml, "U").size(), 3 * f.count);
  EXPECT_EQ(appendedArray(xml, "TimeValue"), std::vector<double>{0.0});
}

TEST(Writers, RefusesWhatItCannotWriteAndLeavesNothing) {
  TempDir tmp;
  ExportOptions o;
  o.perturb = 0.25;
  const Frame scattered = latticeState(smallScene(), o);
  expectError<UsageError>([&] { writeFrame(tmp / "a.vti", Format::Vti, scattered); },
                          tmp / "a.vti" +
                              ": vti holds the cells of an N x N image from the origin; these 256 "
                              "points are not (export --mesh centre|average)");
  expectError<UsageError>(
      [&] { writeFrame(tmp / "a.vtu", Format::Vtu, scattered); },
      tmp / "a.vtu" + ": cannot write format 'vtu' (writes csv, vtp, h5part, vti)");
  expectError<IoError>([&] { writeFrame(tmp / "no/such/a.csv", Format::Csv, scattered); },
                       tmp / "no/such/a.csv: cannot write");
  EXPECT_TRUE(std::filesystem::is_empty(tmp.path()));
}

}  // namespace
}  // namespace wctgv::particles
