#include "core/fs.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <vector>

#include "core/error.hpp"

namespace wctgv {
namespace {

std::string uniqueSuffix() {
  static std::mt19937_64 rng{std::random_device{}()};
  return std::to_string(::getpid()) + "-" + std::to_string(rng() % 1000000007ULL);
}

std::string describe(const std::error_code& ec) {
  return ec.message();
}

// The pid in a staging name ".NAME.wctgv-PID-N" or ".NAME.wctgv-old-PID-N", or 0.
long stagingPid(const std::string& file, const std::string& prefix) {
  if (file.rfind(prefix, 0) != 0) return 0;
  std::string rest = file.substr(prefix.size());
  if (rest.rfind("old-", 0) == 0) rest = rest.substr(4);
  char* end = nullptr;
  const long pid = std::strtol(rest.c_str(), &end, 10);
  return (pid > 0 && end && *end == '-') ? pid : 0;
}

bool processGone(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

// What a killed (SIGKILL, power loss) build of `destination` left beside it: its staging
// directory is removed, and a destination moved aside just before the final rename is put back.
// Only names of processes that no longer exist are touched.
void sweepStale(const fs::path& destination) {
  const std::string prefix = "." + destination.filename().string() + ".wctgv-";
  std::error_code ec;
  fs::directory_iterator it(destination.parent_path(), ec);
  if (ec) return;
  std::vector<fs::path> stale;
  for (const auto& e : it) {
    const std::string name = e.path().filename().string();
    const long pid = stagingPid(name, prefix);
    if (pid > 0 && pid != ::getpid() && processGone(pid)) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) {
    std::error_code ignored;
    const bool movedAside = p.filename().string().rfind(prefix + "old-", 0) == 0;
    if (movedAside && !fs::exists(destination, ignored))
      fs::rename(p, destination, ignored);
    else
      fs::remove_all(p, ignored);
  }
}

}  // namespace

void writeFileAtomic(const fs::path& path, std::string_view data) {
  const fs::path tmp = path.string() + ".tmp-" + uniqueSuffix();
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path.string() + ": cannot write: " + std::strerror(errno));
    out.write(data.data(), static_cast<std::streamsize>(data.size()));
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(tmp, ignored);
      throw IoError(path.string() + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw IoError(path.string() + ": cannot replace: " + describe(ec));
  }
}

std::string readFile(const fs::path& path) {
  std::error_code ec;
  // An ifstream opens a directory and then fails on its size: say what it is.
  if (fs::exists(path, ec) && !fs::is_regular_file(path, ec))
    throw IoError(path.string() + ": is not a regular file (a directory?)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open: " + std::strerror(errno));
  std::string data;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw IoError(path.string() + ": cannot read");
  data.resize(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(data.data(), size);
  if (!in) throw IoError(path.string() + ": read failed");
  return data;
}

std::optional<double> lastNumberAfter(const fs::path& file, const std::string& prefix) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) return std::nullopt;
  const std::streamoff size = in.tellg();
  if (size < 0) return std::nullopt;
  // The last 64 KiB hold the line in a log that is written to as it runs; a longer tail without
  // it (a solver's dying words) widens the window.
  for (std::streamoff window = 65536;; window *= 4) {
    const std::streamoff from = std::max<std::streamoff>(0, size - window);
    in.clear();
    in.seekg(from);
    std::string tail(static_cast<std::size_t>(size - from), '\0');
    in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
    tail.resize(static_cast<std::size_t>(in.gcount()));
    for (std::size_t end = tail.size(); end > 0;) {
      const std::size_t newline = tail.rfind('\n', end - 1);
      if (newline == std::string::npos && from > 0) break;  // cut by the window: the next one
      const std::size_t start = newline == std::string::npos ? 0 : newline + 1;
      if (tail.compare(start, prefix.size(), prefix) == 0) {
        const char* number = tail.c_str() + start + prefix.size();
        char* stop = nullptr;
        const double v = std::strtod(number, &stop);
        if (stop != number) return v;
      }
      if (newline == std::string::npos) break;
      end = newline;
    }
    if (from == 0) return std::nullopt;
  }
}

StagedDirectory::StagedDirectory(const fs::path& destination, bool force)
    : destination_(fs::absolute(destination).lexically_normal()) {
  if (destination_.filename().empty()) destination_ = destination_.parent_path();
  sweepStale(destination_);
  std::error_code ec;
  if (fs::exists(destination_, ec)) {
    if (!fs::is_directory(destination_, ec))
      throw IoError(destination.string() + ": exists and is not a directory");
    if (!fs::is_empty(destination_, ec) && !force)
      throw IoError(destination.string() + ": exists and is not empty; pass --force to replace it");
  }
  const fs::path parent = destination_.parent_path();
  fs::create_directories(parent, ec);
  if (ec) throw IoError(parent.string() + ": cannot create directory: " + describe(ec));
  staging_ = parent / ("." + destination_.filename().string() + ".wctgv-" + uniqueSuffix());
  if (!fs::create_directory(staging_, ec) || ec)
    throw IoError(parent.string() + ": cannot create a directory there: " +
                  (ec ? describe(ec) : std::string("it exists")));
}

StagedDirectory::~StagedDirectory() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedDirectory::commit() {
  std::error_code ec;
  fs::path old;
  if (fs::exists(destination_, ec)) {
    old = destination_.parent_path() /
          ("." + destination_.filename().string() + ".wctgv-old-" + uniqueSuffix());
    fs::rename(destination_, old, ec);
    if (ec) throw IoError(destination_.string() + ": cannot move aside: " + describe(ec));
  }
  fs::rename(staging_, destination_, ec);
  if (ec) {
    std::error_code ignored;
    if (!old.empty()) fs::rename(old, destination_, ignored);
    throw IoError(destination_.string() + ": cannot create: " + describe(ec));
  }
  committed_ = true;
  if (!old.empty()) fs::remove_all(old, ec);
}

}  // namespace wctgv
