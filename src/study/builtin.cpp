#include "study/builtin.hpp"

#include <map>
#include <string>

namespace wctgv::study {
namespace {

// PySPH's EDAC scheme with the transport velocity, the most accurate of its schemes here
// (examples/pysph/), as the specs that run it name it: one text, spliced into each.
const char* const pysphExternal = R"(    external
    {
        label       pysph-edac-tvf;
        command     "/usr/bin/python3 {examples}/pysph/wctgv_pysph.py --scheme edac-tvf --state {state} --output {output} --mach {mach} --reynolds {reynolds} --end-time {endTime} --write-interval {writeInterval}";
        format      pysph;
    }
)";

// Each spec says in its comments why its settings are what they are; the costs are measured on
// 2 cores (docs/performance.md, "Studies").
const std::map<std::string, std::string>& specs() {
  static const std::map<std::string, std::string> s = {
      {"default",
       R"(// The main job's study: both solvers at two resolutions, classic against wc initial
// state, inviscid at Mach 0.1 to t = 1 (the benchmark's headline case, a few minutes on 2 cores).
name    default;
title   "WC-TGV at Mach 0.1, inviscid: OpenFOAM and SPH, classic and wc initial state";
scene
{
    mach            0.1;
    reynolds        inf;
    endTime         1;
    writeInterval   0.02;
}
vary
{
    cells           (32 64);
    initialState    (classic wc);
}
solvers (openfoam sph);
figures (centrePressure centreSpectrum ke convergence workPrecision contours);
// The benchmark's answers, each with a margin over what this study gives (docs/usage.md,
// "Expectations"): at 64^2 the wc start's noise is 0.26 (OpenFOAM) and 0.23 (SPH) of the
// classic one's, the wc start's U_L2 converges at order 2.4 and 3.0, the kinetic energy moves
// by 0.73% at most (SPH at 32^2), and every run stays accurate.
expect
{
    headlineOpenfoam { measure noiseRatio; solver openfoam; cells 64; max 0.35; }
    headlineSph      { measure noiseRatio; solver sph; cells 64; max 0.35; }
    wcOrder          { measure order; norm U_L2; initialState wc; min 1.8; }
    energy           { measure keChange; maxAbs 0.01; }
    accurate         { measure accurateRuns; min 1; }
}
)"},
      {"convergence",
       R"(// Observed orders of both solvers at Re 100, Mach 0.1, t = 0.2. The viscous analytic
// solution carries an O(Ma^2/Re) model error, which floors the velocity error near 2e-4.
name    convergence;
title   "Convergence of OpenFOAM and SPH, Re 100, Mach 0.1";
scene
{
    mach            0.1;
    reynolds        100;
    endTime         0.2;
    writeInterval   0.05;
}
vary
{
    cells           (32 64 128 256);
}
solvers (openfoam sph);
figures (convergence ke workPrecision contours);
)"},
      {"mach",
       R"(// The benchmark's headline figure with real solvers: the centre pressure's relative error
// over time from the classic and the wc initial state, at three Mach numbers, inviscid and
// at Re 1000; the spectral reference shows it with no discretisation error; the SPH with its
// particles fixed (eulerian) and moving (lagrangian).
name    mach;
title   "Classic against weakly-compressible initial state across Mach numbers";
scene
{
    cells           64;
    endTime         1;
    writeInterval   0.02;
}
vary
{
    reynolds        (inf 1000);
    mach            (0.05 0.1 0.2);
    initialState    (classic wc);
    sph.motion      (eulerian lagrangian);
}
solvers (openfoam sph spectral);
figures (centrePressure centreSpectrum ke);
)"},
      {"model-error",
       R"(// The analytic solution's own error and the headline without discretisation: the
// spectral reference (the full equations, no model error) measured against the analytic
// solution like a solver, from the classic and the wc state. The wc errors are the model
// error (O(Ma^2/Re) viscous, O(Ma^3) inviscid in p); the classic ones the benchmark's O(Ma) noise.
name    model-error;
title   "The analytic solution against the spectral reference, t = 1";
scene
{
    cells           64;
    endTime         1;
    writeInterval   0.02;
}
vary
{
    reynolds        (100 1000 inf);
    mach            (0.05 0.1 0.2 0.3);
    initialState    (classic wc);
}
solvers (spectral);
figures (centrePressure ke);
)"},
      {"pysph",
       R"(// PySPH (Debian's python3-pysph), the first external code: its EDAC scheme with the
// transport velocity (the most accurate of its schemes here, examples/pysph/) started from the
// exported classic and wc states, beside OpenFOAM and the built-in SPH, inviscid, as the
// benchmark's test is meant for SPH codes. PySPH runs serially (about 45 s at 32^2, six minutes
// at 64^2, t = 1): the whole study is about half an hour on 2 cores.
name    pysph;
title   "PySPH (EDAC-TVF) beside OpenFOAM and the built-in SPH, inviscid, classic and wc start";
scene
{
    reynolds        inf;
    endTime         1;
    writeInterval   0.02;
)" + std::string(pysphExternal) + R"(}
vary
{
    mach            (0.1 0.2);
    cells           (32 64);
    initialState    (classic wc);
}
solvers (openfoam sph external);
figures (centrePressure ke convergence workPrecision);
)"},
      {"reynolds", R"(// Kinetic-energy decay against exp(-16 pi^2 t / Re).
name    reynolds;
title   "Kinetic-energy decay across Reynolds numbers";
scene
{
    mach            0.1;
    cells           64;
    endTime         1;
    writeInterval   0.05;
}
vary
{
    reynolds        (10 100 1000 inf);
}
solvers (openfoam sph);
figures (ke centrePressure);
)"},
      {"work-precision",
       R"(// Error against run time over resolutions, for OpenFOAM, two SPH diffusion variants and the
// spectral reference with N modes (its errors: the analytic solution's model error): which
// solver reaches a given error first.
name    work-precision;
title   "Work against precision, Re 100, Mach 0.1, t = 0.5";
scene
{
    mach            0.1;
    reynolds        100;
    endTime         0.5;
    writeInterval   0.1;
}
vary
{
    cells           (16 32 64 128);
    sph.diffusion   (molteniColagrossi antuono);
}
solvers (openfoam sph spectral);
figures (workPrecision convergence);
)"},
      {"sph-schemes",
       R"(// The particle solver's two schemes side by side, with PySPH's EDAC-TVF where it is installed
// (a spec whose external command is missing fails that run, the others go on): the headline
// (classic against wc start, t <= 1 from every step), and 32^2 to 64^2 for the convergence. The
// long run and Re 100 are the same spec with `endTime 10` or `reynolds 100` (docs/sph.md).
name    sph-schemes;
title   "SPH schemes: Eulerian (particles fixed), Lagrangian (particles moving), PySPH EDAC-TVF";
scene
{
    mach            0.1;
    reynolds        inf;
    endTime         1;
    writeInterval   0.02;
)" + std::string(pysphExternal) + R"(}
vary
{
    cells           (32 64);
    initialState    (classic wc);
    sph.motion      (eulerian lagrangian);
}
solvers (sph external);
figures (centrePressure ke convergence);
)"},
      {"stability",
       R"(// Stress: acoustic Courant number, Mach up to 0.3, long inviscid runs to t = 20, SPH
// particles moving (sph (lagrangian), its preset) or fixed (sph (eulerian), the default). A run that blows up is a result: its time of blow-up is recorded.
name    stability;
title   "Stability under stress: Courant number, Mach number, particle motion, t = 20";
scene
{
    cells           32;
    reynolds        inf;
    endTime         20;
    writeInterval   0.5;
}
vary
{
    mach            (0.1 0.3);
    courant         (0.2 0.5 1 2);
    sph.courant     (0.5 1 1.5);
    sph.motion      (lagrangian eulerian);
}
solvers (openfoam sph);
figures (stability ke centrePressure);
)"},
  };
  return s;
}

}  // namespace

const std::vector<std::string>& builtinNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& [name, text] : specs()) n.push_back(name);
    return n;
  }();
  return names;
}

const char* builtinSpec(const std::string& name) {
  const auto it = specs().find(name);
  return it == specs().end() ? nullptr : it->second.c_str();
}

}  // namespace wctgv::study
