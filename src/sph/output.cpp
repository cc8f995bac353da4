#include "sph/output.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"

namespace wctgv::sph {
namespace {

// The six dimensional arrays: x, y, u, v, p, rho.
std::vector<std::vector<double>> dimensional(const Particles& p, const Scales& s) {
  const std::size_t n = p.size();
  std::vector<std::vector<double>> a(6, std::vector<double>(n));
  for (std::size_t i = 0; i < n; ++i) {
    a[0][i] = s.toLength(p.x[i]);
    a[1][i] = s.toLength(p.y[i]);
    a[2][i] = s.toVelocity(p.u[i]);
    a[3][i] = s.toVelocity(p.v[i]);
    a[4][i] = s.toPressure(s.pressureOfDensity(p.rho[i]));
    a[5][i] = s.toDensity(p.rho[i]);
  }
  return a;
}

void appendRaw(std::string& out, const void* data, std::size_t bytes) {
  out.append(static_cast<const char*>(data), bytes);
}

}  // namespace

std::string timeName(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", t);
  return buffer;
}

void writeParticles(const std::string& finalDir, const Particles& p, const Scales& s, double time,
                    const analytic::Solution* exact) {
  // Built beside its final name and renamed there: a run killed mid-write leaves no time
  // directory with one file of two (and the next run sweeps the staging directory away).
  StagedDirectory stage(finalDir, true);
  const std::string dir = stage.path().string();
  const auto a = dimensional(p, s);
  const std::size_t n = p.size();

  std::string bin = "wctgv-sph 1 particles " + std::to_string(n) + " time " +
                    shortestText(s.toTime(time)) + " fields x y u v p rho mass float64 LSB\n";
  for (const auto& f : a) appendRaw(bin, f.data(), n * sizeof(double));
  std::vector<double> mass(n);
  for (std::size_t i = 0; i < n; ++i) mass[i] = p.m[i] * s.density * s.length * s.length;
  appendRaw(bin, mass.data(), n * sizeof(double));
  writeFileAtomic(dir + "/particles", bin);

  // VTK XML PolyData: points (x, y, 0), one vertex cell per particle, point data.
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" "
      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<PolyData>\n"
      "<Piece NumberOfPoints=\"" +
      std::to_string(n) + "\" NumberOfVerts=\"" + std::to_string(n) +
      "\">\n<PointData Scalars=\"p\" Vectors=\"U\">\n";
  std::string data;
  auto array = [&](const char* type, const char* name, int comps, std::size_t bytes) {
    xml += std::string("<DataArray type=\"") + type + "\" Name=\"" + name +
           "\" NumberOfComponents=\"" + std::to_string(comps) + "\" format=\"appended\" offset=\"" +
           std::to_string(data.size()) + "\"/>\n";
    const std::uint64_t size = bytes;
    appendRaw(data, &size, sizeof size);
  };
  std::vector<double> U(3 * n, 0.0), pts(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    U[3 * i] = a[2][i];
    U[3 * i + 1] = a[3][i];
    pts[3 * i] = a[0][i];
    pts[3 * i + 1] = a[1][i];
  }
  array("Float64", "U", 3, U.size() * sizeof(double));
  appendRaw(data, U.data(), U.size() * sizeof(double));
  array("Float64", "p", 1, n * sizeof(double));
  appendRaw(data, a[4].data(), n * sizeof(double));
  array("Float64", "rho", 1, n * sizeof(double));
  appendRaw(data, a[5].data(), n * sizeof(double));
  if (exact) {
    std::vector<double> Ue(3 * n, 0.0), Uerr(3 * n, 0.0), pe(n), perr(n), re(n), rerr(n);
    double meanP = 0.0, meanPe = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const analytic::PointValues v = exact->at(p.x[i], p.y[i], time);
      Ue[3 * i] = s.toVelocity(v.u);
      Ue[3 * i + 1] = s.toVelocity(v.v);
      Uerr[3 * i] = a[2][i] - Ue[3 * i];
      Uerr[3 * i + 1] = a[3][i] - Ue[3 * i + 1];
      pe[i] = s.toPressure(v.p);
      perr[i] = a[4][i] - pe[i];
      re[i] = s.toDensity(v.rho);
      rerr[i] = a[5][i] - re[i];
      meanP += a[4][i];
      meanPe += pe[i];
    }
    std::vector<double> perrMeanFree(n);
    const double shift = n ? (meanP - meanPe) / static_cast<double>(n) : 0.0;
    for (std::size_t i = 0; i < n; ++i) perrMeanFree[i] = perr[i] - shift;
    auto add = [&](const char* name, const std::vector<double>& v, int comps) {
      array("Float64", name, comps, v.size() * sizeof(double));
      appendRaw(data, v.data(), v.size() * sizeof(double));
    };
    add("U_exact", Ue, 3);
    add("p_exact", pe, 1);
    add("rho_exact", re, 1);
    add("U_error", Uerr, 3);
    add("p_error", perr, 1);
    add("p_error_meanFree", perrMeanFree, 1);
    add("rho_error", rerr, 1);
  }
  xml += "</PointData>\n<Points>\n";
  array("Float64", "Points", 3, pts.size() * sizeof(double));
  appendRaw(data, pts.data(), pts.size() * sizeof(double));
  xml += "</Points>\n<Verts>\n";
  std::vector<std::int64_t> conn(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    conn[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  array("Int64", "connectivity", 1, n * sizeof(std::int64_t));
  appendRaw(data, conn.data(), n * sizeof(std::int64_t));
  array("Int64", "offsets", 1, n * sizeof(std::int64_t));
  appendRaw(data, offsets.data(), n * sizeof(std::int64_t));
  xml += "</Verts>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  xml += data;
  xml += "\n</AppendedData>\n</VTKFile>\n";
  writeFileAtomic(dir + "/particles.vtp", xml);
  stage.commit();
}

void writeSeries(const std::string& sphDir,
                 const std::vector<std::pair<double, std::string>>& times) {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" "
      "byte_order=\"LittleEndian\">\n<Collection>\n";
  for (const auto& [t, name] : times)
    xml += "<DataSet timestep=\"" + timeName(t) + "\" part=\"0\" file=\"" + name +
           "/particles.vtp\"/>\n";
  xml += "</Collection>\n</VTKFile>\n";
  writeFileAtomic(sphDir + "/particles.pvd", xml);
}

Particles readParticles(const std::string& file, const Scales& s, double& time) {
  const std::string bin = readFile(file);
  const auto eol = bin.find('\n');
  char magic[16] = {};
  unsigned long n = 0;
  double t = 0;
  if (eol == std::string::npos ||
      std::sscanf(bin.c_str(), "%15s 1 particles %lu time %lf", magic, &n, &t) != 3 ||
      std::strcmp(magic, "wctgv-sph") != 0)
    throw InputError(file, 1, "expected the header 'wctgv-sph 1 particles N time T ...'");
  if (bin.size() - eol - 1 != 7 * n * sizeof(double))
    throw InputError(file, 1,
                     "expected " + std::to_string(7 * n * sizeof(double)) +
                         " bytes of data after the header, got " +
                         std::to_string(bin.size() - eol - 1));
  auto field = [&](int k, std::vector<double>& out) {
    out.resize(n);
    std::memcpy(out.data(), bin.data() + eol + 1 + static_cast<std::size_t>(k) * n * sizeof(double),
                n * sizeof(double));
  };
  Particles p;
  std::vector<double> pressure;
  field(0, p.x);
  field(1, p.y);
  field(2, p.u);
  field(3, p.v);
  field(4, pressure);
  field(5, p.rho);
  field(6, p.m);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = s.fromLength(p.x[i]);
    p.y[i] = s.fromLength(p.y[i]);
    p.u[i] = s.fromVelocity(p.u[i]);
    p.v[i] = s.fromVelocity(p.v[i]);
    p.rho[i] = s.fromDensity(p.rho[i]);
    p.m[i] /= s.density * s.length * s.length;
  }
  time = s.fromTime(t);
  return p;
}

}  // namespace wctgv::sph
