// Child processes for a study: the OpenFOAM binaries and the study's own jobs, each with its
// output in a log file. POSIX only, as OpenFOAM is.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

namespace wctgv::process {

// Starts argv[0] (looked up on PATH) with stdout and stderr to `logPath` (truncated; empty:
// ours), in `cwd` when not empty. ExternalError naming the program when it cannot be started.
pid_t spawn(const std::vector<std::string>& argv, const std::string& logPath,
            const std::string& cwd = "");
// Waits for `pid` (or for any child when -1); returns the pid and its wait status. With
// `onInterrupt`, polls: when SIGINT/SIGTERM has arrived (core/interrupt.hpp) it calls it once,
// to pass the signal on to the children, and keeps waiting for them to end.
// `onPoll`, with `onInterrupt`, is called at each poll (every 20 ms) while nothing has ended.
std::pair<pid_t, int> wait(pid_t pid = -1, const std::function<void()>& onInterrupt = {},
                           const std::function<void()>& onPoll = {});
// Runs to completion; the wait status. A SIGINT/SIGTERM received meanwhile is passed on.
int run(const std::vector<std::string>& argv, const std::string& logPath,
        const std::string& cwd = "");

// `s` as one word for sh: as it is when it holds only characters no shell treats specially
// (a plain path, a number), else in single quotes, each ' as '\''.
std::string shellQuoted(const std::string& s);

bool succeeded(int status);
bool interrupted(int status);      // ended by SIGINT or SIGTERM
std::string describe(int status);  // "exited with status 1", "killed by signal 8 (...)"

}  // namespace wctgv::process
