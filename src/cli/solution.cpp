#include "cli/solution.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <vector>

#include "analytic/wctgv_solution.hpp"
#include "cli/common.hpp"
#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"
#include "scene/scales.hpp"

namespace wctgv::cli {

void addSolutionFlags(CLI::App& sub, SolutionOptions& o) {
  sub.add_option("--x", o.x, "x in [0, 1]")->capture_default_str();
  sub.add_option("--y", o.y, "y in [0, 1]")->capture_default_str();
  sub.add_option("--t", o.t, "dimensionless time t* U0/L, >= 0")->capture_default_str();
  sub.add_option("--mach", o.mach, "Mach number U0/c0 in (0, 1)")->capture_default_str();
  sub.add_option("--reynolds", o.reynolds, "Reynolds number U0 L/nu, or inf")
      ->capture_default_str();
  sub.add_option("--viscous", o.viscous,
                 "viscous form: D (nu lap u), N (Newtonian, Stokes), K (kinematic)")
      ->capture_default_str();
  sub.add_flag("--classic", o.classic,
               "the classic incompressible initial state instead of the weakly-compressible one");
  sub.add_option("--grid", o.grid, "print the N x N cell centres instead of one point")
      ->check(CLI::PositiveNumber);
}

void setupSolution(CLI::App& app) {
  auto options = std::make_shared<SolutionOptions>();
  CLI::App* sub = app.add_subcommand(
      "solution", "Print the analytic WC-TGV (dimensionless) as CSV x,y,t,u,v,p,rho,omega");
  addSolutionFlags(*sub, *options);
  sub->add_option("--terms", options->terms,
                  "write each term of the first-order pressure and vorticity (P0 P2 P3 P4 W0 "
                  "W3) on the --grid (default 64) cell centres into DIR, one CSV per term");
  sub->add_flag("--force", options->force, "with --terms: replace DIR if it is not empty");
  sub->callback([options]() {
    if (!options->terms.empty())
      writeTerms(*options, std::cout);
    else
      runSolution(*options, std::cout);
  });
}

analytic::Parameters solutionParameters(const SolutionOptions& o) {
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
  return params;
}

void runSolution(const SolutionOptions& o, std::ostream& out) {
  const analytic::Solution solution(solutionParameters(o));
  printSolution(
      o,
      [&](const std::vector<double>& xs, const std::vector<double>& ys,
          const analytic::FieldArrays& f) {
        solution.evaluateGrid(o.t, xs.data(), xs.size(), ys.data(), ys.size(), 0.0, 0.0, f);
      },
      out);
}

namespace {
std::vector<double> cellCentres(int n) {
  std::vector<double> xs(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < xs.size(); ++i) xs[i] = (static_cast<double>(i) + 0.5) / n;
  return xs;
}
}  // namespace

const std::vector<std::string> kTermNames = {"P0", "P2", "P3", "P4", "W0", "W3"};

void writeTerms(const SolutionOptions& o, std::ostream& out) {
  const analytic::Solution solution(solutionParameters(o));
  const std::vector<double> xs = cellCentres(o.grid > 0 ? o.grid : 64);
  std::vector<std::string> text(kTermNames.size());
  for (std::size_t k = 0; k < kTermNames.size(); ++k) text[k] = "x,y," + kTermNames[k] + "\n";
  for (double y : xs) {
    for (double x : xs) {
      const analytic::Terms t = solution.terms(x, y);
      const double values[] = {t.P0, t.P2, t.P3, t.P4, t.W0, t.W3};
      const std::string at = formatNumber(x) + ',' + formatNumber(y) + ',';
      for (std::size_t k = 0; k < kTermNames.size(); ++k)
        text[k] += at + formatNumber(values[k]) + '\n';
    }
  }
  StagedDirectory dir(o.terms, o.force);
  for (std::size_t k = 0; k < kTermNames.size(); ++k)
    writeFileAtomic(dir.path() / (kTermNames[k] + ".csv"), text[k]);
  dir.commit();
  out << "terms: " << o.terms << "/{P0,P2,P3,P4,W0,W3}.csv on " << xs.size() << " x " << xs.size()
      << " cell centres (scripts/solution-terms " << o.terms << " draws them)\n";
}

void printSolution(const SolutionOptions& o, const GridEvaluator& evaluate, std::ostream& out) {
  std::vector<double> xs, ys;
  if (o.grid > 0) {
    xs = cellCentres(o.grid);
    ys = xs;
  } else {
    xs = {o.x};
    ys = {o.y};
  }
  const std::size_t count = xs.size() * ys.size();
  std::vector<double> u(count), v(count), p(count), rho(count), omega(count);
  evaluate(xs, ys, {u.data(), v.data(), p.data(), rho.data(), omega.data()});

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
