// `wctgv errors`: its flags, which of its three modes a call is (cli/errors_modes.hpp), and the
// table of which flags each mode takes, so that a flag a mode would ignore is refused, not
// silently dropped.
#include "cli/errors.hpp"

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "cli/errors_modes.hpp"
#include "core/error.hpp"
#include "particles/format.hpp"

namespace wctgv::cli {
namespace {

enum Mode : unsigned { Particles = 1, OneCase = 2, Convergence = 4 };
constexpr unsigned OpenFoamCases = OneCase | Convergence;

Mode modeOf(const ErrorsOptions& o) {
  if (!o.particles.empty()) return Particles;
  return o.cases.size() > 1 ? Convergence : OneCase;
}

struct ModeName {
  Mode mode;
  const char* name;
};
const ModeName modeNames[] = {
    {Particles, "--particles (another code's files, against the scene of CASE/system/wctgvDict)"},
    {OneCase, "one OpenFOAM case"},
    {Convergence, "two or more OpenFOAM cases (their orders)"},
};

// How a refusal names a set of modes: the modes a flag is for, or the one of the call.
std::string modesText(unsigned modes) {
  if (modes == OpenFoamCases) return "OpenFOAM cases";
  std::string text;
  for (const ModeName& m : modeNames)
    if (modes & m.mode) text += (text.empty() ? "" : " or ") + std::string(m.name);
  return text;
}

// Given: not the value the flag leaves when absent (ErrorsOptions' default).
template <auto member>
bool given(const ErrorsOptions& o) {
  static const ErrorsOptions absent;
  return o.*member != absent.*member;
}

struct FlagRule {
  const char* flag;
  bool (*given)(const ErrorsOptions&);
  unsigned modes;  // the modes that take it; a flag without a row (--against) goes with any
  bool scene;      // gives the scene of a case without system/wctgvDict
};

// Every flag of setupErrors that not every mode takes.
const FlagRule flagRules[] = {
    {"--time", given<&ErrorsOptions::time>, OpenFoamCases, false},
    {"--require-order", given<&ErrorsOptions::requireOrder>, Convergence, false},
    {"--allow-mixed", given<&ErrorsOptions::allowMixed>, OpenFoamCases, false},
    {"--mach", given<&ErrorsOptions::mach>, OpenFoamCases, true},
    {"--reynolds", given<&ErrorsOptions::reynolds>, OpenFoamCases, true},
    {"--viscous", given<&ErrorsOptions::viscous>, OpenFoamCases, true},
    {"--init", given<&ErrorsOptions::init>, OpenFoamCases, true},
    {"--cell-value", given<&ErrorsOptions::cellValue>, OpenFoamCases, true},
    {"--length", given<&ErrorsOptions::length>, OpenFoamCases, true},
    {"--velocity", given<&ErrorsOptions::velocity>, OpenFoamCases, true},
    {"--density", given<&ErrorsOptions::density>, OpenFoamCases, true},
    {"--p-ref", given<&ErrorsOptions::pRef>, OpenFoamCases, true},
    {"--format", given<&ErrorsOptions::format>, Particles, false},
    {"--fields", given<&ErrorsOptions::fields>, Particles, false},
    {"--times", given<&ErrorsOptions::times>, Particles, false},
    {"--array", given<&ErrorsOptions::particleArray>, Particles, false},
    {"--label", given<&ErrorsOptions::label>, Particles, false},
    {"--dimensional", given<&ErrorsOptions::dimensional>, Particles, false},
    {"--allow-count", given<&ErrorsOptions::allowCount>, Particles, false},
};

// The first flag given that `mode` does not take, as a UsageError naming it and what it is for.
void refuseFlagsOutside(Mode mode, const ErrorsOptions& o) {
  for (const FlagRule& r : flagRules)
    if (!(r.modes & mode) && r.given(o))
      throw UsageError(std::string(r.flag) + " is for " + modesText(r.modes) + ", not " +
                       modesText(mode));
}

}  // namespace

namespace errors {

bool sceneFlagsGiven(const ErrorsOptions& o) {
  for (const FlagRule& r : flagRules)
    if (r.scene && r.given(o)) return true;
  return false;
}

}  // namespace errors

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
  sub->add_option(
         "--format", o->format,
         "... its format: auto (from the extensions), " + particles::formatNames(particles::isRead))
      ->capture_default_str();
  sub->add_option("--fields", o->fields,
                  "... its names of the toolkit's fields, e.g. u=Vel.x,v=Vel.y,p=Press,rho=Rhop");
  sub->add_option("--times", o->times,
                  "... one dimensionless time per file, for files that carry none")
      ->delimiter(',');
  sub->add_option("--array", o->particleArray,
                  "... a PySPH file's particle array (default: fluid)");
  sub->add_option("--label", o->label, "... the code's name in summary.json and the output")
      ->capture_default_str();
  sub->add_flag(
      "--dimensional", o->dimensional,
      "... positions, fields, masses and times in the scene's units (L, U0, rho0, p_ref)");
  sub->add_flag("--allow-count", o->allowCount,
                "... measure files whose particle count is not the scene's N^2");
  // A row naming no flag of these would never refuse anything: a slip the first run shows.
  for (const FlagRule& r : flagRules)
    if (!sub->get_option_no_throw(r.flag))
      throw std::logic_error(std::string("wctgv errors: the flag table names ") + r.flag +
                             ", which is not a flag of the subcommand");
  sub->callback([o]() { runErrors(*o, std::cout, std::cerr); });
}

void runErrors(const ErrorsOptions& o, std::ostream& out, std::ostream& /*err*/) {
  const Mode mode = modeOf(o);
  if (mode == Particles && o.cases.size() != 1)
    throw UsageError("--particles measures one case, got " + std::to_string(o.cases.size()));
  refuseFlagsOutside(mode, o);
  switch (mode) {
    case Particles:
      return errors::runParticleFiles(o, out);
    case OneCase:
      return errors::runOneCase(o, out);
    case Convergence:
      return errors::runConvergence(o, out);
  }
}

}  // namespace wctgv::cli
