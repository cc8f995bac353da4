// The one list of what is measured per time: each errors.csv column with its field, its kind and
// what it means. errors.csv and the errors summary.json, `wctgv errors`' convergence table and
// --require-order, a study's results.csv, orders and summary.json (and through it the report)
// all read their columns from here.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "metrics/case_errors.hpp"

namespace wctgv::metrics {

struct Column {
  std::string name;     // as errors.csv heads it, and as --require-order names it
  std::string field;    // U, p, pMeanFree, rho, omega, ke, pCentre, ...; "" for time
  std::string kind;     // L1, L2, Linf, L1rel, L2rel, Linfrel; value, exact, relerr, ...
  std::string meaning;  // one line
  std::function<double(const TimeErrors&)> value;  // NaN where the solver gave no such field
  // `wctgv errors` prints its observed order over several cases (the value's magnitude) and
  // --require-order may check it.
  bool convergence = false;
  bool studyOrder = false;  // a study's summary.json gives its observed order
  bool table = false;       // a column of the per-time table the commands print (timesTable)
};

// In errors.csv order, time first.
const std::vector<Column>& columns();
// nullptr when no column has the name.
const Column* findColumn(const std::string& name);
std::vector<const Column*> convergenceColumns();
std::vector<const Column*> studyOrderColumns();

// The times measured as the commands print them: the time's name and the table columns, "-"
// where the solver gave no such field; one line a time under a header, each indented two spaces.
std::string timesTable(const std::vector<TimeErrors>& times);

}  // namespace wctgv::metrics
