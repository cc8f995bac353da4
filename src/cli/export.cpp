#include "cli/export.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/error.hpp"
#include "core/text.hpp"
#include "foam/scene_dict.hpp"
#include "particles/initial_state.hpp"
#include "particles/writers.hpp"

namespace wctgv::cli {
namespace {

namespace fs = std::filesystem;

std::string extensionOf(particles::Format f) {
  return particles::info(f).extensions[0];
}

bool isWrittenCells(const particles::FormatInfo& f) {
  return f.written && f.cells;
}

// "csv, vtp, h5part or vti (cells)": what export writes.
std::string writtenList() {
  return particles::formatNames(particles::isWrittenParticles) + " or " +
         particles::formatNames(isWrittenCells) + " (cells)";
}

// The formats export writes, by name or by --output's extension; the readers' others (vtu,
// pysph, ...) are refused by name rather than listed as choices.
particles::Format chosenFormat(const ExportOptions& o, bool cells) {
  using particles::Format;
  const std::string written = writtenList();
  Format f = Format::Auto;
  if (!o.format.empty()) {
    for (const particles::FormatInfo& g : particles::formats())
      if (g.written && o.format == g.name) f = g.format;
    if (f == Format::Auto)
      throw UsageError("--format: expected " + written + ", got '" + o.format + "'");
  } else if (!o.output.empty()) {
    f = particles::formatOfFile(o.output);
  }
  if (f == Format::Auto)
    throw UsageError(
        "--format: required (" + written + ")" +
        (o.output.empty() ? std::string() : " where --output " + o.output + " does not say"));
  if (!particles::info(f).written)
    throw UsageError("--output " + o.output + ": export writes " + written + ", not " +
                     particles::toString(f) + "; give --format");
  if (particles::info(f).cells && !cells)
    throw UsageError("--format " + particles::toString(f) +
                     ": holds cells; pass --mesh centre|average (particles: " +
                     particles::formatNames(particles::isWrittenParticles, " or ") + ")");
  return f;
}

}  // namespace

void setupExport(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* sub = app.add_subcommand(
      "export",
      "Write a case's initial state for another code: particles on the built-in SPH's lattice, "
      "or the mesh's cells (docs/usage.md)");
  sub->add_option("CASE", o->casePath, "a case written by `wctgv init`")->required();
  sub->add_option("--format", o->format,
                  particles::formatNames(particles::isWrittenParticles, " or ") + "; " +
                      particles::formatNames(isWrittenCells) +
                      " for cells (default: from --output's extension)");
  sub->add_option("--output", o->output,
                  "the file (default: CASE/export/initial.<ext>, cells initial-cells.<ext>)");
  sub->add_flag("--dimensional", o->dimensional,
                "in the scene's units (L, U0, rho0, p_ref) rather than dimensionless");
  sub->add_option("--perturb", o->perturb,
                  "F in [0, 0.5): move each particle by up to F dx in x and in y")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the perturbation (std::mt19937_64)")
      ->capture_default_str()
      ->each([o](const std::string&) { o->seedGiven = true; });
  sub->add_option("--mesh", o->mesh,
                  "the N x N cells instead of particles: centre (values at the centres) or "
                  "average (exact cell averages)");
  sub->add_flag("--force", o->force, "replace the output file if it exists");
  sub->callback([o]() { runExport(*o, std::cout); });
}

void runExport(const ExportOptions& o, std::ostream& out) {
  const auto start = std::chrono::steady_clock::now();
  const bool cells = !o.mesh.empty();
  const CellValue value = cells ? parseCellValue(o.mesh, "--mesh") : CellValue::Centre;
  if (cells && o.perturb != 0.0)
    throw UsageError("--perturb: moves particles; it does not go with --mesh");
  if (o.seedGiven && o.perturb == 0.0)
    throw UsageError("--seed " + std::to_string(o.seed) + ": only with --perturb F");
  const particles::Format format = chosenFormat(o, cells);
  const std::string path = !o.output.empty()
                               ? o.output
                               : (fs::path(o.casePath) / "export" /
                                  ((cells ? "initial-cells" : "initial") + extensionOf(format)))
                                     .string();
  std::error_code ec;
  if (fs::exists(path, ec) && !o.force)
    throw UsageError(path + ": exists; pass --force to replace it");

  const Scene scene = foam::readScene(o.casePath);
  particles::ExportOptions eo;
  eo.dimensional = o.dimensional;
  eo.perturb = o.perturb;
  eo.seed = o.seed;
  const particles::Frame frame = cells ? particles::meshState(scene, value, o.dimensional)
                                       : particles::latticeState(scene, eo);

  // The directories are made only now, and removed again if the write fails, so a failed
  // export leaves the case as it was.
  const fs::path dir = fs::path(path).parent_path();
  fs::path made;  // the outermost directory that did not exist
  for (fs::path p = dir; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) made = p;
  if (!made.empty() && !fs::create_directories(dir, ec))
    throw IoError(dir.string() + ": cannot create: " + ec.message());
  try {
    particles::writeFrame(path, format, frame);
  } catch (...) {
    if (!made.empty()) fs::remove_all(made, ec);
    throw;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string what = cells ? frame.source
                           : o.perturb > 0.0
                               ? "particles perturbed by up to " + shortestText(o.perturb) +
                                     " dx (seed " + std::to_string(o.seed) + ")"
                               : "particles";
  out << "wrote " << path << ": " << scene.cells << "x" << scene.cells << " " << what << ", "
      << analytic::toString(scene.initialState) << " state, Ma " << formatNumber(scene.scales.mach)
      << ", " << (o.dimensional ? "dimensional" : "dimensionless") << ", t = 0, "
      << particles::toString(format) << ", " << fourDigits(seconds) << " s\n";
}

}  // namespace wctgv::cli
