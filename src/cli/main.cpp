// The wctgv executable: the CLI11 subcommands of cli/, each its flags and its printing over the
// library. main maps the error tree to exit codes so callers can tell what kind of failure
// happened.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/errors.hpp"
#include "cli/export.hpp"
#include "cli/init.hpp"
#include "cli/reference.hpp"
#include "cli/report.hpp"
#include "cli/solution.hpp"
#include "cli/sph.hpp"
#include "cli/study.hpp"
#include "core/error.hpp"
#include "core/text.hpp"

namespace {

// A parse error as one line, with the nearest subcommand or flag where one was misspelt: the
// first word that is not a flag is the subcommand, and every "--flag" after it that the
// subcommand does not know is named.
std::string usageLine(CLI::App& app, const CLI::ParseError& e, int argc, char** argv) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  auto list = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  int at = 1;
  while (at < argc && argv[at][0] == '-') ++at;
  for (int i = 1; i < at; ++i)
    if (!app.get_option_no_throw(std::string(argv[i]).substr(0, std::string(argv[i]).find('='))))
      return "unknown flag '" + std::string(argv[i]) + "' before the subcommand (one of " +
             list(names) + "; see --help)";
  if (at == argc) return "a subcommand is required: one of " + list(names) + " (see --help)";
  const std::string name = argv[at];
  CLI::App* sub = nullptr;
  for (CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    if (s->get_name() == name) sub = s;
  if (!sub) {
    const std::string near = wctgv::closest(name, names);
    return "unknown subcommand '" + name + "'" +
           (near.empty() ? "" : "; did you mean '" + near + "'?") + " (one of " + list(names) +
           "; see --help)";
  }
  std::vector<std::string> flags;
  for (const CLI::Option* opt : sub->get_options())
    for (const std::string& l : opt->get_lnames()) flags.push_back("--" + l);
  for (int i = at + 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") continue;
    const std::string flag = arg.substr(0, arg.find('='));
    if (sub->get_option_no_throw(flag)) continue;
    const std::string near = wctgv::closest(flag, flags);
    return name + ": unknown flag '" + flag + "'" +
           (near.empty() ? "" : "; did you mean '" + near + "'?") + " (see wctgv " + name +
           " --help)";
  }
  return name + ": " + e.what() + " (see wctgv " + name + " --help)";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "wctgv: cross-verification of mesh and particle solvers on the weakly-compressible "
      "Taylor-Green vortex (SPHERIC Test 22)"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 2 usage (a bad flag or subcommand), 3 a file's content (a case "
      "that contradicts its scene included), 4 a file cannot be read or written, 5 NaN/Inf, 6 "
      "OpenFOAM failed, 7 a --require-order check, 130 interrupted. See docs/cases.md.");
  app.set_version_flag("--version", "wctgv 0.1.0");
  wctgv::cli::setupSolution(app);
  wctgv::cli::setupReference(app);
  wctgv::cli::setupInit(app);
  wctgv::cli::setupExport(app);
  wctgv::cli::setupErrors(app);
  wctgv::cli::setupSph(app);
  wctgv::cli::setupStudy(app);
  wctgv::cli::setupRunCase(app);
  wctgv::cli::setupReport(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version are "errors" to CLI11 that exit 0; every other one is a usage error,
    // exit 2 as in wctgv's own tree, whatever CLI11's code for it.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::cerr << "wctgv: error: " << usageLine(app, e, argc, argv) << '\n';
    return static_cast<int>(wctgv::ExitCode::Usage);
  } catch (const wctgv::Error& e) {
    std::cerr << "wctgv: error: " << e.what() << '\n';
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "wctgv: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
