// A study on disk and its runs:
//
//   DIR/study.dict          the spec as given (a rerun with another spec keeps the cases whose
//                           scene it still has: study/directory.hpp)
//   DIR/cases/<case>/       one `wctgv init` case per combination; both solvers run in it
//   DIR/jobs.txt            the runs still to make, one shell command a line (--emit-jobs)
//   DIR/results.csv         a row per run and written time: parameters, times, every error
//   DIR/summary.json        a record per run, observed orders; what `wctgv report` reads
//
// A run is finished when its record exists (run/record.hpp): a rerun of the study skips it, so an
// interrupted study resumes where it stopped. `wctgv study` is prepare (directory.hpp), then
// pendingJobs and runJobs (jobs.hpp), then collect (results.hpp).
#pragma once

#include "study/directory.hpp"
#include "study/jobs.hpp"
#include "study/options.hpp"
#include "study/results.hpp"
