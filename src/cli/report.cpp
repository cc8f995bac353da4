#include "cli/report.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/error.hpp"
#include "study/lock.hpp"
#include "study/report.hpp"

namespace wctgv::cli {

void setupReport(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* sub = app.add_subcommand(
      "report", "Write a study's error report: report/index.html, report.md, summary.json, plots");
  sub->add_option("STUDY", o->studyDir, "a directory `wctgv study` wrote")->required();
  sub->add_option("--out", o->outDir, "where to write it (default STUDY/report)");
  sub->add_option("--contour-case", o->contourCase,
                  "the case whose fields the contours show (default: the finest case both "
                  "solvers ran, wc preferred)");
  sub->callback([o]() { runReport(*o, std::cout, std::cerr); });
}

void runReport(const ReportOptions& o, std::ostream& out, std::ostream& err) {
  // A study writing the directory: what it has collected so far is complete (summary.json is
  // replaced whole), so the report is made, of those runs, rather than refused.
  const auto writer = study::lockHolder(o.studyDir);
  if (writer && !std::filesystem::exists(o.studyDir + "/summary.json"))
    throw IoError(o.studyDir + "/summary.json: not written yet: a study is writing " + o.studyDir +
                  " (" + writer->text() + "); report when it has finished");
  if (writer)
    err << "wctgv: warning: " << o.studyDir << ": a study is writing it (" << writer->text()
        << "); this report is of the runs its summary.json had when it started, not of those it is "
           "making\n";
  if (!std::filesystem::exists(o.studyDir + "/summary.json"))
    throw IoError(o.studyDir + "/summary.json: not found; run `wctgv study SPEC " + o.studyDir +
                  "` first");
  const std::string outDir = o.outDir.empty() ? o.studyDir + "/report" : o.outDir;
  study::writeContourData(o.studyDir, outDir, out, o.contourCase);
  out.flush();
  study::renderReport(o.studyDir, outDir);
  out << "report: " << outDir << "/index.html (also report.md, summary.json)\n";
}

}  // namespace wctgv::cli
