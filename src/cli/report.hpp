// `wctgv report STUDY`: the study's automated error report, report/index.html (self-contained),
// report/report.md and report/summary.json, with its plots.
#pragma once

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace wctgv::cli {

struct ReportOptions {
  std::string studyDir;
  std::string outDir;       // default STUDY/report
  std::string contourCase;  // default: writeContourData chooses
  std::string expectFile;   // an `expect` block checked instead of the spec's
};

void setupReport(CLI::App& app);
// A warning on `err` when a study is writing the directory (study/lock.hpp).
void runReport(const ReportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace wctgv::cli
