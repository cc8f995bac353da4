// `wctgv report STUDY`: the data the plots need that only the toolkit can compute (fields on a
// grid), then scripts/report.py draws the figures and writes report/index.html, report.md and
// summary.json from the study's summary.json and results.csv.
#pragma once

#include <iosfwd>
#include <string>

namespace wctgv::study {

// OUT/data/contours.csv and contours.json for the finest case that both solvers ran (the wc
// initial state preferred) at its latest time: p and vorticity, exact and per solver, on the
// cell centres. Each solver's field is written as the exact point value plus the solver's own
// error, measured where the solver has its unknowns (cell averages against exact averages,
// particles against the exact value at the particle), so the maps show the solvers' errors and
// not the interpolation's. `caseName` non-empty picks that case instead (UsageError naming the
// study's cases when it is not one of them or no solver finished it). Writes nothing and returns
// false when no case qualifies.
bool writeContourData(const std::string& studyDir, const std::string& outDir, std::ostream& out,
                      const std::string& caseName = "");

// Runs python3 on report.py (WCTGV_SCRIPTS_DIR, else the source tree's scripts/).
// ExternalError when Python or the script fails.
void renderReport(const std::string& studyDir, const std::string& outDir);

}  // namespace wctgv::study
