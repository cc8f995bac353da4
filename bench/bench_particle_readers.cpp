// Reading other codes' particle files (issue 22's targets: a 1024^2 .vtp read and measured in
// <= 3 s; a series of 51 PySPH files of 400^2 particles in <= 10 s). Each benchmark writes its
// file once into a temporary directory, then times readFrame + resolveFields on it (the file in
// the page cache, as a second read of a run's output is).
//   build/bench/wctgv_bench --benchmark_filter=Particles
#include <benchmark/benchmark.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/fs.hpp"
#include "particles/fields.hpp"
#include "particles/readers.hpp"
#include "sph/output.hpp"

namespace {

namespace fs = std::filesystem;
using namespace wctgv;

struct TempDir {
  std::string path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "wctgv-bench-XXXXXX").string();
    path = ::mkdtemp(pattern.data()) ? pattern : std::string();
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

sph::Particles lattice(int n) {
  sph::Particles p;
  const double dx = 1.0 / n;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      p.x.push_back(x);
      p.y.push_back(y);
      p.u.push_back(std::sin(2 * M_PI * x) * std::cos(2 * M_PI * y));
      p.v.push_back(-std::cos(2 * M_PI * x) * std::sin(2 * M_PI * y));
      p.rho.push_back(1.0 + 1e-3 * std::cos(4 * M_PI * x));
      p.m.push_back(dx * dx);
    }
  return p;
}

void read(benchmark::State& state, const std::string& file, particles::Format f) {
  std::size_t n = 0;
  for (auto _ : state) {
    const particles::Frame frame = particles::readFrame(file, f);
    const particles::Resolved r = particles::resolveFields(frame);
    n = r.x.size();
    benchmark::DoNotOptimize(r.u.data());
  }
  state.counters["particles"] = static_cast<double>(n);
  state.counters["MB"] = static_cast<double>(fs::file_size(file)) / 1e6;
}

// The toolkit's own SPH writer: raw appended Float64 (U, p, rho, Points, Int64 vertices).
void BM_ParticlesVtpRawAppended(benchmark::State& state) {
  TempDir tmp;
  const int n = static_cast<int>(state.range(0));
  Scales s;
  sph::writeParticles(tmp.path + "/t", lattice(n), s, 0.0);
  read(state, tmp.path + "/t/particles.vtp", particles::Format::Vtp);
}
BENCHMARK(BM_ParticlesVtpRawAppended)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_ParticlesCsv(benchmark::State& state) {
  TempDir tmp;
  const int n = static_cast<int>(state.range(0));
  const sph::Particles p = lattice(n);
  std::string text = "x,y,u,v,p,rho,mass,volume,h\n";
  char line[256];
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                  p.x[i], p.y[i], p.u[i], p.v[i], (p.rho[i] - 1) * 100, p.rho[i], p.m[i], p.m[i],
                  1.3 / n);
    text += line;
  }
  writeFileAtomic(tmp.path + "/p.csv", text);
  read(state, tmp.path + "/p.csv", particles::Format::Csv);
}
BENCHMARK(BM_ParticlesCsv)->Arg(1024)->Unit(benchmark::kMillisecond);

// A file laid out as PySPH 1.0b1 writes it (particles/fluid/arrays/<prop>, solver_data's t):
// taylor_green's 18 stored properties, float64 except gid (uint32) and pid, tag (int32).
void BM_ParticlesPysph(benchmark::State& state) {
  TempDir tmp;
  const std::size_t n = static_cast<std::size_t>(state.range(0) * state.range(0));
  const std::string file = tmp.path + "/tg_00100.hdf5";
  const hid_t f = H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t g = H5Gcreate2(f, "particles/fluid/arrays", [] {
    const hid_t l = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(l, 1);
    return l;
  }(), H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[1] = {n};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = std::sin(0.001 * static_cast<double>(i));
  for (const char* name : {"V", "au", "av", "aw", "h", "m", "p", "rho", "u", "v", "vmag2", "w",
                           "x", "y", "z", "gid", "pid", "tag"}) {
    const bool integer = name[0] == 'g' || name[0] == 't' || (name[0] == 'p' && name[1] == 'i');
    const hid_t d = H5Dcreate2(g, name, integer ? H5T_NATIVE_INT32 : H5T_NATIVE_DOUBLE, space,
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    std::vector<std::int32_t> ints(n, 1);
    H5Dwrite(d, integer ? H5T_NATIVE_INT32 : H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT,
             integer ? static_cast<const void*>(ints.data()) : values.data());
    H5Dclose(d);
  }
  H5Sclose(space);
  H5Gclose(g);
  const hid_t s = H5Gcreate2(f, "solver_data", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(s, "t", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  const double t = 0.5;
  H5Awrite(a, H5T_NATIVE_DOUBLE, &t);
  H5Aclose(a);
  H5Sclose(scalar);
  H5Gclose(s);
  H5Fclose(f);
  read(state, file, particles::Format::Pysph);
}
BENCHMARK(BM_ParticlesPysph)->Arg(400)->Unit(benchmark::kMillisecond);

}  // namespace
