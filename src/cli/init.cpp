#include "cli/init.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>

#include "cli/common.hpp"
#include "core/interrupt.hpp"
#include "core/text.hpp"
#include "foam/case_writer.hpp"
#include "scene/scene.hpp"

namespace wctgv::cli {

void setupInit(CLI::App& app) {
  auto o = std::make_shared<InitOptions>();
  CLI::App* sub = app.add_subcommand("init", "Write the WC-TGV into a ready-to-run OpenFOAM case");
  sub->add_option("CASE", o->casePath, "case directory to create")->required();
  sub->add_option("--cells", o->cells, "N: an N x N periodic mesh")->capture_default_str();
  sub->add_option("--mach", o->mach, "Mach number U0/c0 in (0, 1)")->capture_default_str();
  sub->add_option("--reynolds", o->reynolds, "Reynolds number U0 L/nu, or inf")
      ->capture_default_str();
  sub->add_option("--init", o->init, "initial state: wc (weakly-compressible) or classic")
      ->capture_default_str();
  sub->add_option("--solver", o->solver, "sonicLiquidFoam (viscous form D) or rhoPimpleFoam (N)")
      ->capture_default_str();
  sub->add_option("--cell-value", o->cellValue,
                  "average (exact cell averages) or centre (sampled at cell centres)")
      ->capture_default_str();
  sub->add_option("--length", o->length, "L [m]")->capture_default_str();
  sub->add_option("--velocity", o->velocity, "U0 [m/s]")->capture_default_str();
  sub->add_option("--density", o->density, "rho0 [kg/m^3]")->capture_default_str();
  sub->add_option("--p-ref", o->pRef, "p_ref [Pa]: the pressure where rho = rho0")
      ->capture_default_str();
  sub->add_option("--end-time", o->endTime, "end time, dimensionless (units of L/U0)")
      ->capture_default_str();
  sub->add_option("--write-interval", o->writeInterval, "time between writes, dimensionless")
      ->capture_default_str();
  sub->add_option("--courant", o->courant, "acoustic Courant number (c0 + U0) dt/dx")
      ->capture_default_str();
  sub->add_option("--format", o->format, "ascii or binary")->capture_default_str();
  sub->add_flag("--force", o->force, "replace CASE if it exists and is not empty");
  sub->add_flag("--allow-long", o->allowLong,
                "write a case of more than 1e6 time steps (refused otherwise: a slip such as "
                "--reynolds 0.001 would plan millions)");
  // Ctrl-C stops at the next file written to the staging directory, which is then removed.
  sub->callback([o]() {
    installInterruptHandlers();
    runInit(*o, std::cout, std::cerr);
  });
}

void runInit(const InitOptions& o, std::ostream& out, std::ostream& err) {
  Scene scene;
  scene.scales.length = o.length;
  scene.scales.velocity = o.velocity;
  scene.scales.density = o.density;
  scene.scales.pRef = o.pRef;
  scene.scales.mach = o.mach;
  scene.scales.reynolds = parseReynolds(o.reynolds);
  setChoice(scene, "solver", o.solver, "--solver");
  scene.viscousForm = viscousFormOf(scene.solver);
  setChoice(scene, "initialState", o.init, "--init");
  setChoice(scene, "cellValue", o.cellValue, "--cell-value");
  setChoice(scene, "format", o.format, "--format");
  scene.cells = o.cells;
  scene.endTime = o.endTime;
  scene.writeInterval = o.writeInterval;
  scene.courant = o.courant;
  scene.validate();
  if (scene.scales.mach > 0.3)
    err << "wctgv: warning: --mach " << o.mach
        << " is above 0.3: the expansion in Ma^2 is no longer accurate there\n";

  const long steps = foam::plannedSteps(scene);
  const auto start = std::chrono::steady_clock::now();
  foam::writeCase(o.casePath, scene, o.force, o.allowLong);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out << "wrote " << o.casePath << ": " << scene.cells << "x" << scene.cells << " cells, "
      << toString(scene.solver) << ", " << analytic::toString(scene.initialState) << " state, Ma "
      << formatNumber(scene.scales.mach) << ", Re " << o.reynolds << ", dt "
      << fourDigits(foam::timeStep(scene)) << " (dimensionless), " << steps << " steps, "
      << toString(scene.format) << ", " << fourDigits(seconds) << " s\n"
      << "next: wctgv run-case " << o.casePath << " --solver openfoam (or --solver sph), then "
      << "wctgv errors " << o.casePath << "\n";
}

}  // namespace wctgv::cli
