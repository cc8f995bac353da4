// What a study collects from its runs: DIR/results.csv (a row per run and written time: case,
// solver, status, times, every scene parameter, every errors.csv column) and DIR/summary.json (a
// record per run with its latest errors, observed orders), what `wctgv report` reads.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "study/spec.hpp"

namespace wctgv::study {

// Writes results.csv and summary.json from the records and errors.csv files there are.
void collect(const Spec& spec, const std::vector<Case>& cases, const std::string& dir,
             const std::string& command, std::ostream& out);

}  // namespace wctgv::study
