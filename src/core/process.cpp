#include "core/process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <string>

#include "core/error.hpp"
#include "core/interrupt.hpp"

extern char** environ;

namespace wctgv::process {

namespace {

// Whether `program` is what posix_spawnp would find: a path, or a name in a directory of PATH.
bool findable(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t at = 0; at <= dirs.size();) {
    std::size_t end = dirs.find(':', at);
    if (end == std::string::npos) end = dirs.size();
    const std::string dir = end == at ? "." : dirs.substr(at, end - at);
    if (::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
    at = end + 1;
  }
  return false;
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const std::string& logPath,
            const std::string& cwd) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  // The log first: the actions run in order, and a relative log path is relative to our
  // directory, not to `cwd`.
  if (!logPath.empty()) {
    posix_spawn_file_actions_addopen(&actions, 1, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  }
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    // ENOENT is also what a missing log directory or `cwd` gives: only blame PATH when the
    // program is really not there.
    std::string why;
    if (!findable(argv[0]))
      why = " (not on PATH: scripts/setup installs OpenFOAM)";
    else
      why = " (log " + (logPath.empty() ? std::string("none") : logPath) + ", in directory " +
            (cwd.empty() ? std::string(".") : cwd) + ")";
    throw ExternalError(argv[0] + ": cannot start: " + std::strerror(rc) + why);
  }
  return pid;
}

std::pair<pid_t, int> wait(pid_t pid, const std::function<void()>& onInterrupt,
                           const std::function<void()>& onPoll) {
  int status = 0;
  bool passedOn = false;
  for (;;) {
    // The handlers restart system calls (SA_RESTART), so a blocking wait would not see a signal.
    const pid_t done = ::waitpid(pid, &status, onInterrupt ? WNOHANG : 0);
    if (done > 0) return {done, status};
    if (done < 0 && errno != EINTR)
      throw ExternalError(std::string("waitpid: ") + std::strerror(errno));
    if (onInterrupt && !passedOn && interruptSignal()) {
      passedOn = true;
      onInterrupt();
    }
    if (onInterrupt && done == 0) {
      if (onPoll) onPoll();
      ::usleep(20000);
    }
  }
}

int run(const std::vector<std::string>& argv, const std::string& logPath, const std::string& cwd) {
  const pid_t pid = spawn(argv, logPath, cwd);
  return wait(pid, [pid] { ::kill(pid, SIGINT); }).second;
}

std::string shellQuoted(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_./-+=:,") == std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

bool succeeded(int status) {
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

bool interrupted(int status) {
  return (WIFSIGNALED(status) && (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)) ||
         (WIFEXITED(status) && WEXITSTATUS(status) == 128 + SIGINT);
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  return "ended with wait status " + std::to_string(status);
}

}  // namespace wctgv::process
