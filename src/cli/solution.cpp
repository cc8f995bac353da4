#include "cli/solution.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "cli/common.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "scene/scales.hpp"

namespace wctgv::cli {

void setupSolution(CLI::App& app) {
  auto options = std::make_shared<SolutionOptions>();
  CLI::App* sub = app.add_subcommand(
      "solution", "Print the analytic WC-TGV (dimensionless) as CSV x,y,t,u,v,p,rho,omega");
  sub->add_option("--x", options->x, "x in [0, 1]")->capture_default_str();
  sub->add_option("--y", options->y, "y in [0, 1]")->capture_default_str();
  sub->add_option("--t", options->t, "dimensionless time t* U0/L, >= 0")->capture_default_str();
  sub->add_option("--mach", options->mach, "Mach number U0/c0 in (0, 1)")->capture_default_str();
  sub->add_option("--reynolds", options->reynolds, "Reynolds number U0 L/nu, or inf")
      ->capture_default_str();
  sub->add_option("--viscous", options->viscous,
                  "viscous form: D (nu lap u), N (Newtonian, Stokes), K (kinematic)")
      ->capture_default_str();
  sub->add_flag("--classic", options->classic,
                "the classic incompressible initial state instead of the weakly-compressible one");
  sub->add_option("--grid", options->grid, "print the N x N cell centres instead of one point")
      ->check(CLI::PositiveNumber);
  sub->callback([options]() { runSolution(*options, std::cout); });
}

void runSolution(const SolutionOptions& o, std::ostream& out) {
  Scales scales;
  scales.mach = o.mach;
  scales.reynolds = parseReynolds(o.reynolds);
  scales.validate();
  if (o.t < 0.0) throw UsageError("--t: expected a time >= 0, got " + formatNumber(o.t));

  analytic::Parameters params;
  params.eps = scales.eps();
  params.nu = scales.nu();
  params.form = analytic::parseViscousForm(o.viscous.c_str(), "--viscous");
  params.state =
      o.classic ? analytic::InitialState::Classic : analytic::InitialState::WeaklyCompressible;
  const analytic::Solution solution(params);

  std::vector<double> xs, ys;
  if (o.grid > 0) {
    const auto n = static_cast<std::size_t>(o.grid);
    xs.resize(n);
    for (std::size_t i = 0; i < n; ++i) xs[i] = (static_cast<double>(i) + 0.5) / o.grid;
    ys = xs;
  } else {
    xs = {o.x};
    ys = {o.y};
  }
  const std::size_t count = xs.size() * ys.size();
  std::vector<double> u(count), v(count), p(count), rho(count), omega(count);
  solution.evaluateGrid(o.t, xs.data(), xs.size(), ys.data(), ys.size(), 0.0, 0.0,
                        {u.data(), v.data(), p.data(), rho.data(), omega.data()});

  out << "x,y,t,u,v,p,rho,omega\n";
  const std::string t = formatNumber(o.t);
  for (std::size_t j = 0; j < ys.size(); ++j) {
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const std::size_t k = j * xs.size() + i;
      out << formatNumber(xs[i]) << ',' << formatNumber(ys[j]) << ',' << t << ','
          << formatNumber(u[k]) << ',' << formatNumber(v[k]) << ',' << formatNumber(p[k]) << ','
          << formatNumber(rho[k]) << ',' << formatNumber(omega[k]) << '\n';
    }
  }
}

}  // namespace wctgv::cli
