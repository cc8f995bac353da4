#include "study/lock.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <ostream>
#include <sstream>
#include <thread>

#include "core/fs.hpp"

namespace wctgv::study {
namespace {

std::string thisHost() {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || name[0] == '\0') return "unknown";
  return name;
}

// "pid 123\nhost node7\n", as writeHolder leaves it; pid 0 for anything else (a holder between
// creating the file and writing its name).
LockHolder readHolder(int fd) {
  char buffer[512];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer, 0);
  LockHolder h;
  std::istringstream in(std::string(buffer, n > 0 ? static_cast<std::size_t>(n) : 0));
  std::string key, pidKey;
  long pid = 0;
  if (!(in >> pidKey >> pid >> key >> h.host) || pidKey != "pid" || key != "host" || pid <= 0)
    return {};
  h.pid = pid;
  if (h.host == thisHost()) h.alive = ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH;
  return h;
}

void writeHolder(int fd, const std::string& path) {
  const std::string text = "pid " + std::to_string(::getpid()) + "\nhost " + thisHost() + "\n";
  if (::ftruncate(fd, 0) != 0 ||
      ::pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    throw IoError(path + ": cannot write the study's lock: " + std::strerror(errno));
}

// flock(2) not available on this file system: the lock file's pid is all there is.
bool noFlock(int e) {
  return e == ENOLCK || e == EOPNOTSUPP || e == ENOTSUP || e == ENOSYS || e == EINVAL;
}

// Whether `fd` is still the file at `path`: a holder releasing its lock removes the file, and a
// descriptor opened on it just before is a lock on nothing.
bool stillThere(int fd, const std::string& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

LockHeld held(const std::string& dir, const std::string& path, const LockHolder& h) {
  if (h.pid == 0)
    return LockHeld(dir + ": being written by another study (" + path + " is held)", h);
  if (!h.alive)
    return LockHeld(dir + ": being written by the runs of a study that ended without them (" +
                        h.text() + "); wait until they finish, or stop them",
                    h);
  return LockHeld(dir + ": being written by another study (" + h.text() +
                      "); wait until it finishes, or stop it",
                  h);
}

LockHeld elsewhere(const std::string& dir, const std::string& path, const LockHolder& h) {
  return LockHeld(dir + ": locked by a study on another host (" + h.text() + "); from " +
                      thisHost() + " it cannot be told whether that one still runs: if not, " +
                      "remove " + path,
                  h);
}

}  // namespace

std::string LockHolder::text() const {
  return "pid " + std::to_string(pid) + " on host " + host;
}

StudyLock::StudyLock(const std::string& dir, std::ostream& warn)
    : dir_(dir), path_((fs::path(dir) / kLockFile).string()) {
  std::error_code ec;
  madeDir_ = fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw IoError(dir + ": cannot create the study directory: " +
                  (ec ? ec.message() : std::string("not a directory")));
  LockHolder previous;
  try {
    for (int attempt = 0;; ++attempt) {
      // Not O_CLOEXEC: the runs the study starts inherit the lock (see lock.hpp).
      const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT, 0644);
      if (fd < 0)
        throw IoError(path_ + ": cannot create the study's lock: " + std::strerror(errno));
      if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
        if (!stillThere(fd, path_)) {
          ::close(fd);
          continue;
        }
        fd_ = fd;
        previous = readHolder(fd);
        break;
      }
      const int e = errno;
      const LockHolder h = readHolder(fd);
      if (noFlock(e)) {
        if (h.pid > 0 && h.host != thisHost()) {
          ::close(fd);
          throw elsewhere(dir, path_, h);
        }
        if (h.pid > 0 && h.alive) {
          ::close(fd);
          throw held(dir, path_, h);
        }
        fd_ = fd;
        previous = h;
        break;
      }
      ::close(fd);
      if (e != EWOULDBLOCK) throw IoError(path_ + ": cannot lock: " + std::strerror(e));
      // A holder that has not written its name yet, or `wctgv report` looking for one: held for
      // a moment only, so look again for half a second before refusing.
      if ((h.pid == 0 || !h.alive) && attempt < 50) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      throw held(dir, path_, h);
    }
    if (previous.pid > 0 && previous.host != thisHost()) throw elsewhere(dir, path_, previous);
    writeHolder(fd_, path_);
  } catch (...) {
    if (fd_ >= 0) ::close(fd_);         // the file stays: it is another's, or names the one before
    if (madeDir_) fs::remove(dir, ec);  // only when empty
    throw;
  }
  if (previous.pid > 0)
    warn << "wctgv: warning: " << dir << ": taking over the lock of " << previous.text()
         << ", which ended without releasing it\n";
}

StudyLock::~StudyLock() {
  // Removed before it is unlocked, so that nobody locks the file after we let go of it.
  ::unlink(path_.c_str());
  ::close(fd_);
  std::error_code ec;
  if (madeDir_) fs::remove(dir_, ec);  // only when empty
}

std::optional<LockHolder> lockHolder(const std::string& dir) {
  const std::string path = (fs::path(dir) / kLockFile).string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<LockHolder> holder;
  if (::flock(fd, LOCK_SH | LOCK_NB) == 0) {
    ::flock(fd, LOCK_UN);
  } else if (errno == EWOULDBLOCK) {
    holder = readHolder(fd);
  } else if (noFlock(errno)) {
    const LockHolder h = readHolder(fd);
    if (h.pid > 0 && h.alive) holder = h;
  }
  ::close(fd);
  return holder;
}

}  // namespace wctgv::study
