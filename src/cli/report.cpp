#include "cli/report.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "study/expect.hpp"
#include "study/lock.hpp"
#include "study/report.hpp"
#include "study/spec.hpp"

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
  sub->add_option("--expect", o->expectFile,
                  "check the study against the `expect` block in FILE instead of its spec's");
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
  const std::string specPath = o.studyDir + "/study.dict";
  const study::Spec spec = study::parseSpec(readFile(specPath), specPath);
  // Checked first: a bad --expect file fails before anything is written, and the report
  // shows the results (OUT/data/checks.json) in its "Checks" and "At a glance".
  const auto expectations =
      o.expectFile.empty() ? spec.expect : study::readExpectFile(o.expectFile, spec);
  const auto checks = study::checkExpectations(o.studyDir, spec, expectations);
  fs::create_directories(outDir + "/data");
  writeFileAtomic(outDir + "/data/checks.json", study::checksJson(checks));
  // Before the figures: a report that fails to render must not leave an earlier junit.xml.
  writeFileAtomic(outDir + "/junit.xml", study::junitXml(spec.name, checks));
  study::writeContourData(o.studyDir, outDir, out, o.contourCase);
  out.flush();
  study::renderReport(o.studyDir, outDir);
  out << "report: " << outDir << "/index.html (also report.md, summary.json, junit.xml)\n";
  std::size_t failed = 0;
  for (const auto& c : checks) {
    if (c.passed) continue;
    ++failed;
    out << "check failed: " << c.expectation.name << " (" << c.expectation.file << ":"
        << c.expectation.line << "): " << c.message << "\n";
  }
  if (!checks.empty())
    out << "checks: " << checks.size() - failed << " of " << checks.size() << " passed\n";
  if (failed > 0)
    throw CheckFailed(std::to_string(failed) + " of " + std::to_string(checks.size()) +
                      " expectations not met (" + outDir + "/junit.xml)");
}

}  // namespace wctgv::cli
