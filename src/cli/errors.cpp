#include "cli/errors.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "core/error.hpp"
#include "core/text.hpp"
#include "core/time.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/convergence.hpp"
#include "metrics/norm_table.hpp"
#include "particles/fields.hpp"
#include "particles/format.hpp"
#include "run/particle_files.hpp"
#include "run/runner.hpp"
#include "scene/scene.hpp"

namespace wctgv::cli {
namespace {

bool sceneFlagsGiven(const ErrorsOptions& o) {
  return !o.mach.empty() || !o.reynolds.empty() || !o.viscous.empty() || !o.init.empty() ||
         !o.cellValue.empty() || o.length != Scales{}.length || o.velocity != Scales{}.velocity ||
         o.density != Scales{}.density || o.pRef != Scales{}.pRef;
}

Scene sceneOf(const ErrorsOptions& o, const std::string& casePath, long meshCells) {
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
                     ": no system/wctgvDict; scene flags need --mach and --reynolds (and "
                     "--viscous, --init, --length, ... where not the default); without any the "
                     "scene is taken from the case files");
  Scene s;
  s.scales.length = o.length;
  s.scales.velocity = o.velocity;
  s.scales.density = o.density;
  s.scales.pRef = o.pRef;
  s.scales.mach = parseNumber(o.mach, "--mach");
  s.scales.reynolds = parseReynolds(o.reynolds);
  if (!o.viscous.empty()) setChoice(s, "viscousForm", o.viscous, "--viscous");
  if (!o.init.empty()) setChoice(s, "initialState", o.init, "--init");
  // Without the scene we cannot know how cells were initialised: compare with centre values.
  setChoice(s, "cellValue", o.cellValue.empty() ? "centre" : o.cellValue, "--cell-value");
  s.cells = static_cast<int>(std::lround(std::sqrt(static_cast<double>(meshCells))));
  s.validate();
  return s;
}

// "--require-order NORM=MIN": NORM, one of the convergence columns, and MIN.
std::pair<const metrics::Column*, double> requiredOrder(const std::string& req) {
  const auto eq = req.find('=');
  const metrics::Column* norm = metrics::findColumn(req.substr(0, eq));
  char* end = nullptr;
  const double min = eq == std::string::npos ? NAN : std::strtod(req.c_str() + eq + 1, &end);
  if (!norm || !norm->convergence || eq == std::string::npos || end == req.c_str() + eq + 1 ||
      *end != '\0' || !std::isfinite(min)) {
    std::string names;
    for (const auto* c : metrics::convergenceColumns())
      names += (names.empty() ? "" : ", ") + c->name;
    throw UsageError("--require-order: expected NORM=MIN with NORM one of " + names + "; got '" +
                     req + "'");
  }
  return {norm, min};
}

// Orders are only orders when the cases are one scene on several meshes: a call that mixes
// Reynolds numbers or solvers would print a meaningless slope.
void requireOneScene(const std::vector<std::string>& cases, const run::Runner& runner) {
  std::optional<Scene> first;
  std::string firstPath;
  for (const std::string& path : cases) {
    if (!std::filesystem::exists(foam::sceneDictPath(path))) continue;  // scene from the flags
    const Scene scene = foam::readScene(path);
    if (!first) {
      first = scene;
      firstPath = path;
      continue;
    }
    std::string keys;
    for (const std::string& d : differingKeys(*first, scene)) {
      const std::string key = d.substr(0, d.find(' '));
      // The format is how the numbers are stored, not which.
      if (key == "cells" || key == "format" || !runner.reads(key)) continue;
      keys += (keys.empty() ? "" : ", ") + d;
    }
    if (!keys.empty())
      throw UsageError("convergence needs one scene on several meshes: " + path + " differs from " +
                       firstPath + " in " + keys +
                       "; only cells may differ (--allow-mixed to "
                       "compare them anyway)");
  }
}

}  // namespace

void setupErrors(CLI::App& app) {
  auto o = std::make_shared<ErrorsOptions>();
  CLI::App* sub = app.add_subcommand(
      "errors",
      "Measure what OpenFOAM wrote against the analytic WC-TGV; several cases of one scene: "
      "orders. The case is first checked against its scene (docs/cases.md): a contradiction is "
      "an error (exit 3) with nothing written; errors.csv keeps every time measured so far");
  sub->add_option("CASE", o->cases, "case directories (one study: same scene but the mesh)")
      ->required();
  sub->add_option("--time", o->time, "times: 'all', 'latest', 0.1,0.2 or ranges 0.1:0.5")
      ->capture_default_str();
  sub->add_option("--against", o->against,
                  "analytic (the first-order solution) or spectral (the full equations, no model "
                  "error; computed once, cached in CASE/postProcessing/wctgv-reference/)")
      ->capture_default_str();
  sub->add_option("--require-order", o->requireOrder,
                  "NORM=MIN, e.g. U_L2=1.8: exit 7 when the observed order is lower");
  sub->add_flag("--allow-mixed", o->allowMixed,
                "compare cases whose scenes differ in more than the cell count");
  sub->add_option(
      "--mach", o->mach,
      "scene of a case without system/wctgvDict, instead of the one its files give: Mach number");
  sub->add_option("--reynolds", o->reynolds, "... Reynolds number or inf");
  sub->add_option("--viscous", o->viscous, "... viscous form D, N or K (default D)");
  sub->add_option("--init", o->init, "... initial state wc or classic (default wc)");
  sub->add_option("--cell-value", o->cellValue, "... average or centre (default centre)");
  sub->add_option("--length", o->length, "... L [m]");
  sub->add_option("--velocity", o->velocity, "... U0 [m/s]");
  sub->add_option("--density", o->density, "... rho0 [kg/m^3]");
  sub->add_option("--p-ref", o->pRef, "... p_ref [Pa]");
  sub->add_option("--particles", o->particles,
                  "another code's particle output, measured against the scene of CASE: a "
                  "directory (PySPH's output among them), a .pvd, a glob or one file; writes "
                  "CASE/postProcessing/wctgv-particles/");
  sub->add_option("--format", o->format,
                  "... its format: auto (from the extensions), " +
                      particles::formatNames(particles::isRead))
      ->capture_default_str();
  sub->add_option("--fields", o->fields,
                  "... its names of the toolkit's fields, e.g. u=Vel.x,v=Vel.y,p=Press,rho=Rhop");
  sub->add_option("--times", o->times,
                  "... one dimensionless time per file, for files that carry none")
      ->delimiter(',');
  sub->add_option("--array", o->particleArray, "... a PySPH file's particle array (default: fluid)");
  sub->add_option("--label", o->label, "... the code's name in summary.json and the output")
      ->capture_default_str();
  sub->add_flag("--dimensional", o->dimensional,
                "... positions, fields, masses and times in the scene's units (L, U0, rho0, p_ref)");
  sub->add_flag("--allow-count", o->allowCount,
                "... measure files whose particle count is not the scene's N^2");
  sub->callback([o]() { runErrors(*o, std::cout, std::cerr); });
}

namespace {

// `--particles`: one case, its scene, another code's files.
void runParticleErrors(const ErrorsOptions& o, std::ostream& out) {
  if (o.cases.size() != 1)
    throw UsageError("--particles measures one case, got " + std::to_string(o.cases.size()));
  if (sceneFlagsGiven(o))
    throw UsageError("--particles: the scene is CASE/system/wctgvDict's; scene flags (--mach, "
                     "...) are for OpenFOAM cases without one");
  if (o.time != "all" || !o.requireOrder.empty())
    throw UsageError("--particles measures every file; --time and --require-order are for "
                     "OpenFOAM cases");
  const std::string& path = o.cases[0];
  std::error_code ec;
  if (!std::filesystem::is_directory(path, ec)) throw IoError(path + ": no such case directory");
  run::ParticleFileOptions po;
  po.format = particles::parseFormat(o.format, "--format");
  po.fields = particles::parseFieldMap(o.fields, "--fields");
  po.particleArray = o.particleArray;
  po.times = o.times;
  po.dimensional = o.dimensional;
  po.allowCount = o.allowCount;
  po.against = metrics::parseAgainst(o.against, "--against");
  po.solver = o.label;
  out << metrics::timesTable(run::measureParticleFiles(path, o.particles, po, out).times);
}

}  // namespace

void runErrors(const ErrorsOptions& o, std::ostream& out, std::ostream& /*err*/) {
  if (!o.particles.empty()) return runParticleErrors(o, out);
  if (o.format != "auto" || !o.fields.empty() || !o.times.empty() || o.dimensional ||
      o.allowCount || !o.particleArray.empty() || o.label != "external")
    throw UsageError("--format, --fields, --times, --array, --label, --dimensional and "
                     "--allow-count go with --particles");
  // What can be checked before anything is measured is checked first, so that a bad flag or a
  // missing case leaves no errors.csv written for the cases before it.
  if (!o.requireOrder.empty() && o.cases.size() < 2)
    throw UsageError("--require-order needs two or more cases");
  for (const std::string& req : o.requireOrder) requiredOrder(req);
  const metrics::Against against = metrics::parseAgainst(o.against, "--against");
  for (const std::string& path : o.cases) {
    std::error_code ec;
    if (!std::filesystem::is_directory(path, ec)) throw IoError(path + ": no such case directory");
  }
  const run::Runner& openfoam = run::runner("openfoam", "errors");
  if (o.cases.size() > 1 && !o.allowMixed) requireOneScene(o.cases, openfoam);
  run::MeasureOptions mo;
  mo.times = o.time;
  mo.against = against;
  mo.requireRun = true;
  mo.sceneSource = "the flags --mach, --reynolds, ...";
  // Without flags: each case's wctgvDict, or the scene its files give.
  if (sceneFlagsGiven(o))
    mo.scene = [&o](const std::string& path, long cells) { return sceneOf(o, path, cells); };
  std::vector<run::Measured> results;
  int failures = 0;
  std::optional<ExitCode> firstCode;
  std::string firstMessage;
  std::exception_ptr first;  // rethrown as it is when it was the only failure
  for (const std::string& path : o.cases) {
    results.push_back(openfoam.measure(path, mo, out));
    const run::Measured& r = results.back();
    out << metrics::timesTable(r.times);
    failures += r.failures;
    if (!firstCode && r.firstCode) {
      firstCode = r.firstCode;
      firstMessage = r.firstMessage;
      first = r.first;
    }
  }

  if (results.size() > 1) {
    // Convergence at each case's latest measured time, which must be the same time.
    const auto norms = metrics::convergenceColumns();
    std::vector<metrics::MeshErrors> meshes;
    for (const auto& r : results) {
      if (r.times.empty()) throw InputError(r.path + ": no time could be measured");
      metrics::MeshErrors m{r.scene.cells, r.times.back().time, {}};
      for (const auto* c : norms) m.errors.push_back(c->value(r.times.back()));
      meshes.push_back(std::move(m));
      if (const auto k = metrics::atAnotherTime(meshes))
        throw UsageError("convergence needs one time in every case: " + results[*k].path +
                         " ends at " + formatNumber(meshes[*k].time) + ", " + results[0].path +
                         " at " + formatNumber(meshes[0].time) + " (use --time)");
    }
    const auto orders = metrics::observedOrders(meshes, norms);
    out << "\nconvergence at t = " << formatNumber(meshes[0].time) << " (dimensionless)\n  N     ";
    for (const auto* c : norms) out << std::left << std::setw(15) << c->name;
    out << '\n';
    for (std::size_t i = 0; i < results.size(); ++i) {
      out << "  " << std::left << std::setw(6) << results[i].scene.cells;
      for (const auto& q : orders) out << std::setw(15) << scientificText(q.errors[i]);
      out << '\n';
    }
    out << "  order ";
    for (const auto& q : orders) {
      std::ostringstream s;
      s << std::fixed << std::setprecision(2) << q.order;
      out << std::setw(15) << s.str();
    }
    out << '\n';
    for (const std::string& req : o.requireOrder) {
      const auto [column, min] = requiredOrder(req);
      const std::string& norm = column->name;
      const double q = orders[static_cast<std::size_t>(
                                  std::find(norms.begin(), norms.end(), column) - norms.begin())]
                           .order;
      if (!(q >= min))
        throw CheckFailed("observed order of " + norm + " is " + fourDigits(q) +
                          ", required >= " + formatNumber(min));
      out << "check: order of " << norm << " " << fourDigits(q) << " >= " << formatNumber(min)
          << ": ok\n";
    }
  }
  if (failures == 1) std::rethrow_exception(first);
  if (failures > 1)
    throw Error(*firstCode, firstMessage + "; " + std::to_string(failures - 1) +
                                " more time(s) could not be measured");
}

}  // namespace wctgv::cli
