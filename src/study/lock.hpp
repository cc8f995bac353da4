// A study directory's lock, DIR/.lock: held while a `wctgv study` writes DIR, so that a second
// study on DIR (another terminal, a CI retry) is refused at once instead of running every run
// into the same case folders at the same time.
//
// The lock is flock(2) on DIR/.lock, which names its holder (pid and host) for the messages. The
// kernel drops a flock when the last descriptor of the file goes, so a study killed outright
// (SIGKILL, the OOM killer, a crash) leaves the file but not the lock: the next study takes it
// over, saying so. The study's runs inherit the descriptor (run-case, and OpenFOAM under it): a
// study killed alone leaves its runs writing, and DIR stays locked until they end. Where the file
// system has no flock (ENOLCK, as on some network mounts), the file's pid is the lock: a holder
// on this host that is gone (kill(pid, 0): ESRCH) is taken over, one on another host is not.
#pragma once

#include <iosfwd>
#include <optional>
#include <string>

#include "core/error.hpp"

namespace wctgv::study {

// The lock file's name in a study directory: what `--force` and the "not a study" check leave.
inline constexpr const char* kLockFile = ".lock";

struct LockHolder {
  long pid = 0;  // 0: not known (a lock file being written, or not ours)
  std::string host;
  bool alive = true;         // false: a process of this host that is gone (its runs hold the lock)
  std::string text() const;  // "pid 123 on host node7"
};

// A second study on a directory being written: names the directory and the holder.
class LockHeld : public IoError {
 public:
  LockHeld(const std::string& message, LockHolder holder)
      : IoError(message), holder_(std::move(holder)) {}
  const LockHolder& holder() const noexcept { return holder_; }

 private:
  LockHolder holder_;
};

class StudyLock {
 public:
  // Takes DIR's lock, making DIR when it is missing. LockHeld when another process holds it;
  // a lock its holder left without releasing is taken over with a warning line on `warn`.
  // IoError when DIR or the lock file cannot be made.
  StudyLock(const std::string& dir, std::ostream& warn);
  // Releases: removes DIR/.lock, and DIR when this lock made it and nothing else was written.
  ~StudyLock();
  StudyLock(const StudyLock&) = delete;
  StudyLock& operator=(const StudyLock&) = delete;

 private:
  std::string dir_, path_;
  int fd_ = -1;
  bool madeDir_ = false;
};

// Who holds DIR's lock now; none when nobody does (no lock file, or one its holder left).
std::optional<LockHolder> lockHolder(const std::string& dir);

}  // namespace wctgv::study
