// The SPH scheme's stability, measured (issue 23): how fast a small perturbation grows, and how
// fast the flow's mirror symmetry x -> 1 - x (u -> -u, v -> v) is lost.
//
//   wctgv_sph_stability [--cells N] [--mach M] [--reynolds R|inf] [--state vortex|rest]
//                       [--time T] [--interval dt] [--eps E] [--seed S] [--disorder D]
//                       [--mode twin|mirror] [key=value ...]
//
// key=value sets an `sph` parameter of wctgvDict (shiftStrength=2, diffusion=none, ...); as in
// the sph block, motion=M selects that motion's preset and the other keys are laid over it.
// twin: a second solver started with a seeded random perturbation of size E in u, v and rho
// (and E dx in x, y); prints, at every interval, the difference's norm over E (velocity and
// c0 rho: the acoustic energy norm; positions over dx), the growth rate over the interval per
// unit time and the amplification per step. mirror: one solver (perturbed by E where E > 0); the
// defect of the velocity field interpolated on the cell centres (fieldDefect), and the one between
// particle (i, j) and its mirror (N-1-i, j), each relative to the velocity's norm, and
// the kinetic energy's and the velocity's error against the analytic solution at the particles.
// --disorder D displaces the lattice by up to D dx (seeded) before the initial state is taken.
// Not a benchmark of speed: a measurement tool, docs/sph.md quotes its tables.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "core/error.hpp"
#include "scene/scene.hpp"
#include "sph/solution.hpp"
#include "sph/solver.hpp"

namespace {

using wctgv::Scene;
using wctgv::sph::Particles;
using wctgv::sph::Solver;

struct Options {
  Scene scene;
  bool rest = false, twin = true;
  double time = 1.0, interval = 0.05, eps = 1e-12, disorder = 0;
  unsigned seed = 1;
};

Options parse(int argc, char** argv) {
  Options o;
  std::vector<std::pair<std::string, std::string>> settings;
  o.scene.cells = 32;
  o.scene.scales.mach = 0.1;
  o.scene.scales.reynolds = std::numeric_limits<double>::infinity();
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto next = [&]() -> std::string {
      if (a + 1 >= argc) throw wctgv::UsageError(arg + ": expected a value");
      return argv[++a];
    };
    if (arg == "--cells") {
      o.scene.cells = std::stoi(next());
    } else if (arg == "--mach") {
      o.scene.scales.mach = std::stod(next());
    } else if (arg == "--reynolds") {
      const std::string r = next();
      o.scene.scales.reynolds = r == "inf" ? std::numeric_limits<double>::infinity() : std::stod(r);
    } else if (arg == "--state") {
      const std::string s = next();
      if (s != "vortex" && s != "rest") throw wctgv::UsageError("--state: vortex or rest");
      o.rest = s == "rest";
    } else if (arg == "--time") {
      o.time = std::stod(next());
    } else if (arg == "--interval") {
      o.interval = std::stod(next());
    } else if (arg == "--eps") {
      o.eps = std::stod(next());
    } else if (arg == "--seed") {
      o.seed = static_cast<unsigned>(std::stoul(next()));
    } else if (arg == "--disorder") {
      o.disorder = std::stod(next());
    } else if (arg == "--mode") {
      const std::string m = next();
      if (m != "twin" && m != "mirror") throw wctgv::UsageError("--mode: twin or mirror");
      o.twin = m == "twin";
    } else if (arg.find('=') != std::string::npos) {
      settings.emplace_back(arg.substr(0, arg.find('=')), arg.substr(arg.find('=') + 1));
    } else {
      throw wctgv::UsageError("unknown argument " + arg);
    }
  }
  // As the sph block reads them: motion=... selects its preset, the other keys are laid over it.
  for (const auto& [key, value] : settings)
    if (key == "motion")
      o.scene.sph = wctgv::sphPreset(wctgv::parseParticleMotion(value, key));
  for (const auto& [key, value] : settings) {
    const auto* f = wctgv::findField(wctgv::sphFields(), key);
    if (!f) throw wctgv::UsageError(key + "=" + value + ": no sph parameter " + key);
    if (f->kind == wctgv::FieldKind::Choice)
      f->setWord(o.scene.sph, value, key);
    else if (f->kind == wctgv::FieldKind::Switch)
      f->setNumber(o.scene.sph, value == "true" || value == "on" || value == "1" ? 1.0 : 0.0);
    else
      f->setNumber(o.scene.sph, std::stod(value));
  }
  o.scene.endTime = o.time;
  o.scene.writeInterval = o.interval;
  return o;
}

// The lattice (optionally disordered), the state at rest or the analytic one at t = 0.
Particles start(const Options& o) {
  const int n = o.scene.cells;
  const double dx = 1.0 / n;
  Particles p;
  const std::size_t count = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
  for (auto* a : {&p.x, &p.y, &p.u, &p.v, &p.rho, &p.m}) a->assign(count, 0.0);
  std::mt19937_64 random(o.seed + 1000);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(j * n + i);
      p.x[k] = (i + 0.5) * dx + o.disorder * dx * uniform(random);
      p.y[k] = (j + 0.5) * dx + o.disorder * dx * uniform(random);
    }
  if (o.rest) {
    for (std::size_t k = 0; k < count; ++k) p.rho[k] = 1.0;
  } else {
    const wctgv::analytic::Solution exact(wctgv::sph::solutionParameters(o.scene));
    exact.evaluate(0.0, p.x.data(), p.y.data(), count,
                   {p.u.data(), p.v.data(), nullptr, p.rho.data(), nullptr});
  }
  for (std::size_t k = 0; k < count; ++k) p.m[k] = p.rho[k] * dx * dx;
  return p;
}

void perturb(Particles& p, double eps, double dx, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.u[k] += eps * uniform(random);
    p.v[k] += eps * uniform(random);
    p.rho[k] += eps * uniform(random);
    p.x[k] += eps * dx * uniform(random);
    p.y[k] += eps * dx * uniform(random);
  }
}

double periodic(double d) {
  return d - std::round(d);
}

struct Norms {
  double flow, position;  // sqrt(mean(du^2 + dv^2 + c0^2 drho^2)), sqrt(mean(dx^2 + dy^2)) / dx
  double worstX = 0, worstY = 0;  // mirror: where the velocity's defect is largest
};

Norms difference(const Particles& a, const Particles& b, double c0, double dx) {
  double f = 0, x = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double du = a.u[k] - b.u[k], dv = a.v[k] - b.v[k], dr = c0 * (a.rho[k] - b.rho[k]);
    const double ex = periodic(a.x[k] - b.x[k]), ey = periodic(a.y[k] - b.y[k]);
    f += du * du + dv * dv + dr * dr;
    x += ex * ex + ey * ey;
  }
  const double n = static_cast<double>(a.size());
  return {std::sqrt(f / n), std::sqrt(x / n) / dx};
}

// || (u + u', v - v') || / || (u, v) || over the pairs (i, j), (N-1-i, j) (the primes: the
// mirror particle), and the positions' defect |x + x' - 1|, |y - y'| over dx (RMS).
Norms mirrorDefect(const Particles& p, int n, double dx) {
  double d = 0, norm = 0, x = 0, worst = -1, wx = 0, wy = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::size_t>(j * n + i);
      const auto b = static_cast<std::size_t>(j * n + n - 1 - i);
      const double du = p.u[a] + p.u[b], dv = p.v[a] - p.v[b];
      const double ex = periodic(p.x[a] + p.x[b] - 1.0), ey = periodic(p.y[a] - p.y[b]);
      d += du * du + dv * dv;
      if (du * du + dv * dv > worst) {
        worst = du * du + dv * dv;
        wx = p.x[a];
        wy = p.y[a];
      }
      norm += p.u[a] * p.u[a] + p.v[a] * p.v[a];
      x += ex * ex + ey * ey;
    }
  return {norm > 0 ? std::sqrt(d / norm) : std::sqrt(d / (n * n)), std::sqrt(x / (n * n)) / dx, wx,
          wy};
}

// The same defect of the velocity field: the particles' Shepard interpolation
// sum_j u_j W_cj V_j / sum_j W_cj V_j (Wendland C2 of smoothing length h) on the N x N cell
// centres, cell (i, j) against (N-1-i, j). Insensitive to which particle went where when the
// lattice rearranges.
double fieldDefect(const Particles& p, int n, double h) {
  const wctgv::sph::WendlandC2 w(h);
  const double dx = 1.0 / n, radius = w.radius();
  std::vector<double> u(static_cast<std::size_t>(n * n)), v(u.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double xc = (i + 0.5) * dx, yc = (j + 0.5) * dx;
      double su = 0, sv = 0, sw = 0;
      for (std::size_t k = 0; k < p.size(); ++k) {
        const double ex = periodic(p.x[k] - xc), ey = periodic(p.y[k] - yc);
        if (std::abs(ex) >= radius || std::abs(ey) >= radius) continue;
        const double f = w.value(std::hypot(ex, ey)) * p.m[k] / p.rho[k];
        su += f * p.u[k];
        sv += f * p.v[k];
        sw += f;
      }
      u[static_cast<std::size_t>(j * n + i)] = su / sw;
      v[static_cast<std::size_t>(j * n + i)] = sv / sw;
    }
  double d = 0, norm = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::size_t>(j * n + i);
      const auto b = static_cast<std::size_t>(j * n + n - 1 - i);
      d += (u[a] + u[b]) * (u[a] + u[b]) + (v[a] - v[b]) * (v[a] - v[b]);
      norm += u[a] * u[a] + v[a] * v[a];
    }
  return std::sqrt(d / norm);
}

// The kinetic energy sum m |u|^2 / 2 and the velocity's L2 error relative to the analytic one at
// the particles' positions.
void flowErrors(const Particles& p, const wctgv::analytic::Solution& exact, double t, double& ke,
                double& uError) {
  const std::size_t n = p.size();
  std::vector<double> u(n), v(n);
  exact.evaluate(t, p.x.data(), p.y.data(), n, {u.data(), v.data(), nullptr, nullptr, nullptr});
  double e = 0, norm = 0;
  ke = 0;
  for (std::size_t k = 0; k < n; ++k) {
    ke += 0.5 * p.m[k] * (p.u[k] * p.u[k] + p.v[k] * p.v[k]);
    e += (p.u[k] - u[k]) * (p.u[k] - u[k]) + (p.v[k] - v[k]) * (p.v[k] - v[k]);
    norm += u[k] * u[k] + v[k] * v[k];
  }
  uError = norm > 0 ? std::sqrt(e / norm) : std::sqrt(e / static_cast<double>(n));
}

int run(const Options& o) {
  const double dx = 1.0 / o.scene.cells, c0 = 1.0 / o.scene.scales.mach;
  Solver a(o.scene);
  Particles s = start(o);
  if (!o.twin && o.eps > 0) perturb(s, o.eps, dx, o.seed);
  a.setState(s);
  std::printf("# %d^2, Mach %g, Re %g, %s, dt %.6g, h %.6g\n", o.scene.cells, o.scene.scales.mach,
              o.scene.scales.reynolds, o.rest ? "rest" : "vortex", a.timeStep(),
              a.smoothingLength());
  if (o.twin) {
    Solver b(o.scene);
    perturb(s, o.eps, dx, o.seed);
    b.setState(s);
    Norms d0 = difference(a.particles(), b.particles(), c0, dx);
    std::printf("%8s %12s %12s %10s %12s\n", "t", "flow/eps", "x/(eps dx)", "rate", "per step");
    std::printf("%8.4f %12.4e %12.4e\n", 0.0, d0.flow / o.eps, d0.position / o.eps);
    long steps = 0;
    for (double t = o.interval; t <= o.time + 1e-9; t += o.interval) {
      a.advance(t);
      b.advance(t);
      const Norms d = difference(a.particles(), b.particles(), c0, dx);
      const double rate = std::log(d.flow / d0.flow) / o.interval;
      const double perStep =
          std::pow(d.flow / d0.flow, 1.0 / static_cast<double>(a.steps() - steps));
      std::printf("%8.4f %12.4e %12.4e %10.3f %12.8f\n", t, d.flow / o.eps, d.position / o.eps,
                  rate, perStep);
      std::fflush(stdout);
      d0 = d;
      steps = a.steps();
    }
    return 0;
  }
  const wctgv::analytic::Solution exact(wctgv::sph::solutionParameters(o.scene));
  double ke0 = 0, e0 = 0;
  flowErrors(a.particles(), exact, 0.0, ke0, e0);
  std::printf("%8s %12s %12s %12s %12s %12s %14s\n", "t", "field", "particles", "x defect",
              "ke_relerr", "U_L2rel", "worst at");
  auto line = [&](double t) {
    const Norms m = mirrorDefect(a.particles(), o.scene.cells, dx);
    double ke = 0, e = 0;
    flowErrors(a.particles(), exact, t, ke, e);
    std::printf("%8.4f %12.4e %12.4e %12.4e %12.4e %12.4e %6.3f %6.3f\n", t,
                fieldDefect(a.particles(), o.scene.cells, a.smoothingLength()), m.flow, m.position,
                ke / (ke0 * exact.kineticEnergy(t) / exact.kineticEnergy(0.0)) - 1.0, e, m.worstX,
                m.worstY);
    std::fflush(stdout);
  };
  line(0.0);
  for (double t = o.interval; t <= o.time + 1e-9; t += o.interval) {
    a.advance(t);
    line(t);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parse(argc, argv));
  } catch (const wctgv::Error& e) {
    std::fprintf(stderr, "wctgv_sph_stability: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wctgv_sph_stability: %s\n", e.what());
    return 2;
  }
}
