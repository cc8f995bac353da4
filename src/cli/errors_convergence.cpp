// `wctgv errors CASE CASE...`: the cases of one scene on several meshes, each measured as one
// case is, then the observed order of each norm at their common latest time, and the
// --require-order checks on it.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

#include "cli/errors_modes.hpp"
#include "core/text.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/convergence.hpp"
#include "scene/scene.hpp"

namespace wctgv::cli::errors {
namespace {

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

// The orders at each case's latest measured time, which must be the same time.
void printOrders(const ErrorsOptions& o, const std::vector<run::Measured>& results,
                 std::ostream& out) {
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
    const double q = orders[static_cast<std::size_t>(std::find(norms.begin(), norms.end(), column) -
                                                     norms.begin())]
                         .order;
    if (!(q >= min))
      throw CheckFailed("observed order of " + norm + " is " + fourDigits(q) +
                        ", required >= " + formatNumber(min));
    out << "check: order of " << norm << " " << fourDigits(q) << " >= " << formatNumber(min)
        << ": ok\n";
  }
}

}  // namespace

void runConvergence(const ErrorsOptions& o, std::ostream& out) {
  for (const std::string& req : o.requireOrder) requiredOrder(req);
  const CaseSet set = checkCases(o);
  if (!o.allowMixed) requireOneScene(o.cases, set.openfoam);
  const Measurements m = measureCases(o, set, out);
  printOrders(o, m.cases, out);
  throwFailures(m);
}

}  // namespace wctgv::cli::errors
