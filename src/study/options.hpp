// How `wctgv study` runs: what its flags say, to the directory, the job list and the job pool.
#pragma once

#include <iosfwd>
#include <string>

namespace wctgv::study {

struct StudyOptions {
  int cores = 0;           // cores to fill with jobs; 0: the machine's
  int sphThreads = 1;      // threads of each SPH (or external) run, under a spec's `threads`: one
                           // core each by default, as runs in parallel scale better than threads
                           // within one
  bool force = false;      // start over: remove DIR, every finished run included
  bool keep = false;       // another spec: move the cases it no longer has to DIR/kept/
  bool allowLong = false;  // cases of more than 1e6 time steps (foam::kMaxSteps), as init's flag
  std::string executable;  // the wctgv that runs the jobs; empty: this process's executable
  // Where the progress line goes while runs are in flight (runs done/running/left, each
  // running run's simulated time, an ETA); null: none. `redraw`: one line redrawn in place
  // about every second (a terminal), else a line every 10 s (a log).
  std::ostream* progress = nullptr;
  bool redraw = false;
  double progressEvery = 0;  // seconds between progress lines; 0: 1 redrawn, 10 in a log
};

}  // namespace wctgv::study
