#include "cli/reference.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "core/text.hpp"
#include "run/reference.hpp"

namespace wctgv::cli {

void setupReference(CLI::App& app) {
  auto o = std::make_shared<ReferenceOptions>();
  CLI::App* sub = app.add_subcommand(
      "reference",
      "Print the pseudo-spectral solution of the full compressible equations (no model error) as "
      "CSV x,y,t,u,v,p,rho,omega");
  addSolutionFlags(*sub, *o);
  sub->add_option("--modes", o->modes, "grid points per direction of the spectral solver")
      ->capture_default_str();
  sub->add_flag("!--no-check", o->check,
                "skip the self-check (the same run with 1.5x the modes and half the step)");
  sub->callback([o]() { runReference(*o, std::cout, std::cerr); });
}

void runReference(const ReferenceOptions& o, std::ostream& out, std::ostream& err) {
  const analytic::Parameters params = solutionParameters(o);
  reference::Options options;
  options.modes = o.modes;
  const reference::Run run = reference::solve(params, {o.t}, options, o.check);
  const reference::Snapshot& s = run.snapshots.back();
  err << "reference: " << o.modes << "^2 modes, " << run.steps << " RK4 steps";
  if (o.check)
    err << ", self-check against " << run.checkModes
        << "^2 modes at half the step: " << scientificText(run.selfCheck);
  err << '\n';
  if (o.check && !(run.selfCheck <= run::kReferenceTolerance))
    err << "wctgv: warning: not converged to " << scientificText(run::kReferenceTolerance)
        << ": the two runs differ by " << scientificText(run.selfCheck) << " (more --modes)\n";
  printSolution(
      o,
      [&](const std::vector<double>& xs, const std::vector<double>& ys,
          const analytic::FieldArrays& f) {
        s.evaluateGrid(xs.data(), xs.size(), ys.data(), ys.size(), 0.0, 0.0, f);
      },
      out);
}

}  // namespace wctgv::cli
