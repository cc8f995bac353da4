#include "cli/errors.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "foam/case_reader.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/case_errors.hpp"
#include "metrics/convergence.hpp"
#include "metrics/error_table.hpp"

namespace wctgv::cli {
namespace {

bool sceneFlagsGiven(const ErrorsOptions& o) {
  return !o.mach.empty() || !o.reynolds.empty() || !o.viscous.empty() || !o.init.empty() ||
         !o.cellValue.empty() || o.length != 1.0 || o.velocity != 1.0 || o.density != 1.0 ||
         o.pRef != 0.0;
}

Scene sceneOf(const ErrorsOptions& o, const std::string& casePath, const foam::PolyMesh& mesh) {
  const std::string dict = foam::sceneDictPath(casePath);
  if (std::filesystem::exists(dict)) {
    if (sceneFlagsGiven(o))
      throw UsageError(dict +
                       " holds the scene of this case; scene flags (--mach, ...) are only "
                       "for a case without it");
    return foam::readScene(casePath);
  }
  if (o.mach.empty() || o.reynolds.empty())
    throw UsageError(casePath +
                     ": no system/wctgvDict; give the scene with --mach and --reynolds "
                     "(and --viscous, --init, --length, ... where not the default)");
  Scene s;
  s.scales.length = o.length;
  s.scales.velocity = o.velocity;
  s.scales.density = o.density;
  s.scales.pRef = o.pRef;
  s.scales.mach = parseNumber(o.mach, "--mach");
  s.scales.reynolds = parseReynolds(o.reynolds);
  s.viscousForm =
      analytic::parseViscousForm(o.viscous.empty() ? "D" : o.viscous.c_str(), "--viscous");
  s.initialState = analytic::parseInitialState(o.init.empty() ? "wc" : o.init.c_str(), "--init");
  // Without the scene we cannot know how cells were initialised: compare with centre values.
  s.cellValue = parseCellValue(o.cellValue.empty() ? "centre" : o.cellValue, "--cell-value");
  s.cells = static_cast<int>(std::lround(std::sqrt(static_cast<double>(mesh.cells))));
  s.validate();
  return s;
}

// "--require-order NORM=MIN": the index of NORM among the table's norms and MIN.
std::pair<int, double> requiredOrder(const std::string& req) {
  static const char* names[] = {"U_L2",   "U_Linf",   "p_L2",      "pMeanFree_L2",
                                "rho_L2", "omega_L2", "ke_relerr", "pCentre_relerr"};
  const auto eq = req.find('=');
  const std::string norm = req.substr(0, eq);
  int k = 0;
  while (k < 8 && norm != names[k]) ++k;
  char* end = nullptr;
  const double min = eq == std::string::npos ? NAN : std::strtod(req.c_str() + eq + 1, &end);
  if (k == 8 || eq == std::string::npos || end == req.c_str() + eq + 1 || *end != '\0' ||
      !std::isfinite(min))
    throw UsageError(
        "--require-order: expected NORM=MIN with NORM one of U_L2, U_Linf, p_L2, "
        "pMeanFree_L2, rho_L2, omega_L2, ke_relerr, pCentre_relerr; got '" +
        req + "'");
  return {k, min};
}

std::string fmt(double v) {
  std::ostringstream s;
  s << std::setprecision(4) << std::scientific << v;
  return s.str();
}

}  // namespace

void setupErrors(CLI::App& app) {
  auto o = std::make_shared<ErrorsOptions>();
  CLI::App* sub = app.add_subcommand(
      "errors", "Measure what OpenFOAM wrote against the analytic WC-TGV; several cases: orders");
  sub->add_option("CASE", o->cases, "case directories (one study: same scene but the mesh)")
      ->required();
  sub->add_option("--time", o->time, "times: 'all', 'latest', 0.1,0.2 or ranges 0.1:0.5")
      ->capture_default_str();
  sub->add_option("--require-order", o->requireOrder,
                  "NORM=MIN, e.g. U_L2=1.8: exit 7 when the observed order is lower");
  sub->add_option("--mach", o->mach, "scene of a case without system/wctgvDict: Mach number");
  sub->add_option("--reynolds", o->reynolds, "... Reynolds number or inf");
  sub->add_option("--viscous", o->viscous, "... viscous form D, N or K (default D)");
  sub->add_option("--init", o->init, "... initial state wc or classic (default wc)");
  sub->add_option("--cell-value", o->cellValue, "... average or centre (default centre)");
  sub->add_option("--length", o->length, "... L [m]");
  sub->add_option("--velocity", o->velocity, "... U0 [m/s]");
  sub->add_option("--density", o->density, "... rho0 [kg/m^3]");
  sub->add_option("--p-ref", o->pRef, "... p_ref [Pa]");
  sub->callback([o]() { runErrors(*o, std::cout, std::cerr); });
}

MeasuredCase measureCase(const ErrorsOptions& o, const std::string& path, std::ostream& out) {
  const foam::CaseReader reader(path);
  MeasuredCase r{path, sceneOf(o, path, reader.mesh()), {}, 0, std::nullopt, {}, nullptr};
  const metrics::FvMesh fv(reader.mesh());
  const auto times = foam::selectTimes(reader.times(), o.time);
  for (const auto& t : times) {
    try {
      metrics::FieldSet f;
      f.U = reader.field(t, "U").values;
      f.p = reader.field(t, "p").values;
      if (reader.hasField(t, "rho")) f.rho = reader.field(t, "rho").values;
      r.times.push_back(metrics::timeErrors(r.scene, fv, f, r.scene.scales.fromTime(t.value),
                                            t.name, path + "/" + t.name));
    } catch (const Error& e) {
      // Reported once by the caller, as one line: the first failure, and how many more.
      ++r.failures;
      if (!r.firstCode) {
        r.firstCode = e.code();
        r.firstMessage = e.what();
        r.first = std::current_exception();
      }
    }
  }
  // A run where every time failed must not replace the results of an earlier, good one.
  if (!r.times.empty())
    metrics::writeErrorFiles(path, "wctgv", toString(r.scene.solver), r.scene, r.times);
  out << path << ": " << r.times.size() << " times, " << r.scene.cells << "x" << r.scene.cells
      << ", Ma " << formatNumber(r.scene.scales.mach) << ", acoustic noise "
      << fmt(metrics::acousticNoise(r.scene, r.times)) << " -> "
      << (r.times.empty() ? std::string("nothing written")
                          : path + "/postProcessing/wctgv/errors.csv")
      << "\n";
  out << "  time        U_L2        p_L2        pMeanFree_L2 rho_L2      omega_L2    ke_relerr   "
         "pCentre_relerr\n";
  for (const auto& t : r.times)
    out << "  " << std::left << std::setw(11) << t.timeName << ' ' << fmt(t.U.l2) << "  "
        << fmt(t.p.l2) << "  " << fmt(t.pMeanFree.l2) << "   "
        << (t.hasRho ? fmt(t.rho.l2) : std::string("-         ")) << "  " << fmt(t.omega.l2) << "  "
        << fmt(t.keRelError) << "  " << fmt(t.pCentreRelError) << '\n';
  return r;
}

void runErrors(const ErrorsOptions& o, std::ostream& out, std::ostream& /*err*/) {
  // What can be checked before anything is measured is checked first, so that a bad flag or a
  // missing case leaves no errors.csv written for the cases before it.
  if (!o.requireOrder.empty() && o.cases.size() < 2)
    throw UsageError("--require-order needs two or more cases");
  for (const std::string& req : o.requireOrder) requiredOrder(req);
  for (const std::string& path : o.cases) {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) throw IoError(path + ": no such case directory");
  }
  std::vector<MeasuredCase> results;
  int failures = 0;
  std::optional<ExitCode> firstCode;
  std::string firstMessage;
  std::exception_ptr first;  // rethrown as it is when it was the only failure
  for (const std::string& path : o.cases) {
    results.push_back(measureCase(o, path, out));
    const MeasuredCase& r = results.back();
    failures += r.failures;
    if (!firstCode && r.firstCode) {
      firstCode = r.firstCode;
      firstMessage = r.firstMessage;
      first = r.first;
    }
  }

  if (results.size() > 1) {
    // Convergence at each case's latest measured time, which must be the same time.
    std::vector<double> h;
    std::vector<const metrics::TimeErrors*> last;
    for (const auto& r : results) {
      if (r.times.empty()) throw InputError(r.path + ": no time could be measured");
      last.push_back(&r.times.back());
      h.push_back(1.0 / r.scene.cells);
      if (std::abs(r.times.back().time - results[0].times.back().time) > 1e-9)
        throw UsageError("convergence needs one time in every case: " + r.path + " ends at " +
                         formatNumber(r.times.back().time) + ", " + results[0].path + " at " +
                         formatNumber(results[0].times.back().time) + " (use --time)");
    }
    const char* names[] = {"U_L2",   "U_Linf",   "p_L2",      "pMeanFree_L2",
                           "rho_L2", "omega_L2", "ke_relerr", "pCentre_relerr"};
    auto value = [](const metrics::TimeErrors& t, int k) {
      switch (k) {
        case 0:
          return t.U.l2;
        case 1:
          return t.U.linf;
        case 2:
          return t.p.l2;
        case 3:
          return t.pMeanFree.l2;
        case 4:
          return t.hasRho ? t.rho.l2 : NAN;
        case 5:
          return t.omega.l2;
        case 6:
          return std::abs(t.keRelError);
        default:
          return std::abs(t.pCentreRelError);
      }
    };
    out << "\nconvergence at t = " << formatNumber(last[0]->time) << " (dimensionless)\n  N     ";
    for (const char* n : names) out << std::left << std::setw(15) << n;
    out << '\n';
    for (std::size_t i = 0; i < results.size(); ++i) {
      out << "  " << std::left << std::setw(6) << results[i].scene.cells;
      for (int k = 0; k < 8; ++k) out << std::setw(15) << fmt(value(*last[i], k));
      out << '\n';
    }
    out << "  order ";
    std::vector<double> orders;
    for (int k = 0; k < 8; ++k) {
      std::vector<double> e;
      for (const auto* t : last) e.push_back(value(*t, k));
      orders.push_back(metrics::observedOrder(h, e));
      std::ostringstream s;
      s << std::fixed << std::setprecision(2) << orders.back();
      out << std::setw(15) << s.str();
    }
    out << '\n';
    for (const std::string& req : o.requireOrder) {
      const auto [k, min] = requiredOrder(req);
      const std::string norm = names[k];
      const double q = orders[static_cast<std::size_t>(k)];
      if (!(q >= min))
        throw CheckFailed("observed order of " + norm + " is " + formatNumber(q) +
                          ", required >= " + formatNumber(min));
      out << "check: order of " << norm << " " << formatNumber(q) << " >= " << formatNumber(min)
          << ": ok\n";
    }
  }
  if (failures == 1) std::rethrow_exception(first);
  if (failures > 1)
    throw Error(*firstCode, firstMessage + "; " + std::to_string(failures - 1) +
                                " more time(s) could not be measured");
}

}  // namespace wctgv::cli
