// Runs the wctgv executable as a user does: a child process with its stdout and stderr captured,
// so tests see the exit code and the exact messages.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern char** environ;

namespace wctgv::testing {

struct Outcome {
  int exitCode = -1;  // -1 when killed by a signal
  int signal = 0;
  std::string out, err;
};

// Started child: stdout and stderr go to files under `scratch`. With `ownGroup` it leads a
// process group of its own, so that signalGroup reaches what it starts too (a study's runs).
class Child {
 public:
  Child(const std::vector<std::string>& args, const std::string& scratch, bool ownGroup = false)
      : outFile_(scratch + "/.stdout"), errFile_(scratch + "/.stderr"), ownGroup_(ownGroup) {
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    if (ownGroup) {
      posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
      posix_spawnattr_setpgroup(&attr, 0);
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, outFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&actions, 2, errFile_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, &attr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
  }
  ~Child() {
    if (pid_ > 0 && ownGroup_) ::kill(-pid_, SIGKILL);
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  pid_t pid() const { return pid_; }
  bool running() {
    if (waited_ || pid_ <= 0) return false;
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) finish(status);
    return r == 0;
  }
  void signal(int signo) {
    if (pid_ > 0) ::kill(pid_, signo);
  }
  void signalGroup(int signo) {
    if (pid_ > 0 && ownGroup_) ::kill(-pid_, signo);
  }
  Outcome wait() {
    if (pid_ <= 0) {
      outcome_.err = "could not start the process";
      return outcome_;
    }
    if (!waited_) {
      int status = 0;
      ::waitpid(pid_, &status, 0);
      finish(status);
    }
    outcome_.out = slurp(outFile_);
    outcome_.err = slurp(errFile_);
    ::unlink(outFile_.c_str());
    ::unlink(errFile_.c_str());
    return outcome_;
  }

 private:
  void finish(int status) {
    waited_ = true;
    if (WIFEXITED(status)) outcome_.exitCode = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) outcome_.signal = WTERMSIG(status);
  }
  static std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string outFile_, errFile_;
  bool ownGroup_ = false;
  pid_t pid_ = -1;
  bool waited_ = false;
  Outcome outcome_;
};

inline Outcome runProcess(const std::vector<std::string>& args, const std::string& scratch) {
  Child child(args, scratch);
  return child.wait();
}

}  // namespace wctgv::testing
