// The wctgv executable: the CLI11 subcommands of cli/, each its flags and its printing over the
// library. main maps the error tree to exit codes so callers can tell what kind of failure
// happened.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/errors.hpp"
#include "cli/init.hpp"
#include "cli/reference.hpp"
#include "cli/report.hpp"
#include "cli/solution.hpp"
#include "cli/sph.hpp"
#include "cli/study.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "wctgv: cross-verification of mesh and particle solvers on the weakly-compressible "
      "Taylor-Green vortex (SPHERIC Test 22)"};
  app.require_subcommand(1);
  // One line, as every other wctgv error: CLI11's default adds a second ("Run with --help...").
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "wctgv: error: " + std::string(e.what()) + " (see --help)\n";
  });
  app.set_version_flag("--version", "wctgv 0.1.0");
  wctgv::cli::setupSolution(app);
  wctgv::cli::setupReference(app);
  wctgv::cli::setupInit(app);
  wctgv::cli::setupErrors(app);
  wctgv::cli::setupSph(app);
  wctgv::cli::setupStudy(app);
  wctgv::cli::setupRunCase(app);
  wctgv::cli::setupReport(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const wctgv::Error& e) {
    std::cerr << "wctgv: error: " << e.what() << '\n';
    return e.exitCode();
  } catch (const std::exception& e) {
    std::cerr << "wctgv: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
