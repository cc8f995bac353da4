// File-system helpers that keep the promise "nothing half-written is left behind".
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace wctgv {

namespace fs = std::filesystem;

// Writes `data` to a temporary file beside `path`, then renames it over `path`: readers see the
// old file or the new one, never a part. IoError naming the path on failure.
void writeFileAtomic(const fs::path& path, std::string_view data);

// The whole file, or IoError naming it.
std::string readFile(const fs::path& path);

// The number after `prefix` on the last line of `file` that starts with it and has a number there
// ("Time = 0.25" with "Time = "): a log's latest progress. Searched from the end, so that a
// long log is not read whole while its writer appends to it; none when no line has it or the
// file cannot be read.
std::optional<double> lastNumberAfter(const fs::path& file, const std::string& prefix);

// A directory built under a temporary name beside its destination and moved there by commit():
// if the builder is destroyed before commit (an exception, an interrupted run), the temporary
// directory is removed and the destination is untouched. A staging directory left by a process
// that was killed outright (SIGKILL) is removed by the next StagedDirectory of the same
// destination.
class StagedDirectory {
 public:
  // IoError when `destination` exists and is not an empty directory, unless `force`; also when
  // its parent cannot be created or written.
  StagedDirectory(const fs::path& destination, bool force);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const fs::path& path() const { return staging_; }  // where to build
  void commit();                                     // replace the destination with the build

 private:
  fs::path destination_, staging_;
  bool committed_ = false;
};

}  // namespace wctgv
