// A study's directory, DIR: made for a spec, kept for a rerun of it (which resumes), or adopted by
// another spec, which keeps the cases whose scene it still has:
//
//   DIR/study.dict          the spec as given
//   DIR/cases/<case>/       one `wctgv init` case per combination; every solver runs in it
//   DIR/kept/               (--keep) the cases another spec no longer has
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "study/options.hpp"
#include "study/spec.hpp"

namespace wctgv::study {

// DIR/cases, where each case is DIR/cases/<case name>.
std::string casesDir(const std::string& dir);

// Makes DIR (and the cases not made yet) for the spec; UsageError when DIR holds something that
// is not a study, unless force. A study of another spec keeps every case whose scene the spec
// still has, with its finished runs, and drops (or with keep moves to DIR/kept/) the others,
// saying so on `out`; with force it starts over. The cases in expansion order.
std::vector<Case> prepare(const Spec& spec, const std::string& dir, const StudyOptions& options,
                          std::ostream& out);

}  // namespace wctgv::study
