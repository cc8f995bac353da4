#include "study/directory.hpp"

#include <map>
#include <ostream>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "study/lock.hpp"

namespace wctgv::study {

std::string casesDir(const std::string& dir) {
  return dir + "/cases";
}

namespace {

// `dir/name`, or `dir/name.1`, `.2`, ... where that is taken.
fs::path freeName(const fs::path& dir, const std::string& name) {
  fs::path p = dir / name;
  for (int i = 1; fs::exists(p); ++i) p = dir / (name + "." + std::to_string(i));
  return p;
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw IoError(from.string() + ": cannot move to " + to.string() + ": " + ec.message());
}

// Another spec on a study: a case directory is identified by its scene (its wctgvDict's text),
// so each case of the new spec whose scene a directory already has takes that directory with its
// finished runs (renamed where the new spec names it otherwise); the directories of scenes the
// new spec no longer has are removed, or with `keep` moved to DIR/kept/. The cases pass through
// DIR/.previous, so that an adoption stopped half-way is finished by the next one.
void adopt(const std::vector<Case>& cases, const std::string& dir, bool keep, std::ostream& out) {
  const fs::path previous = fs::path(dir) / ".previous";
  std::error_code ec;
  fs::create_directories(previous, ec);
  if (ec) throw IoError(previous.string() + ": cannot create: " + ec.message());
  if (fs::is_directory(casesDir(dir)))
    for (const auto& e : fs::directory_iterator(casesDir(dir)))
      renameOrThrow(e.path(), freeName(previous, e.path().filename().string()));
  std::map<std::string, fs::path> byScene;
  for (const auto& e : fs::directory_iterator(previous))
    if (fs::is_regular_file(foam::sceneDictPath(e.path().string())))
      byScene.emplace(readFile(foam::sceneDictPath(e.path().string())), e.path());
  fs::create_directories(casesDir(dir), ec);
  if (ec) throw IoError(casesDir(dir) + ": cannot create: " + ec.message());
  int reused = 0, dropped = 0;
  for (const Case& c : cases) {
    const auto it = byScene.find(foam::sceneDictText(c.scene));
    if (it == byScene.end()) continue;
    renameOrThrow(it->second, fs::path(casesDir(dir)) / c.name);
    byScene.erase(it);
    ++reused;
  }
  for (const auto& e : fs::directory_iterator(previous)) {
    ++dropped;
    if (keep) {
      fs::create_directories(fs::path(dir) / "kept");
      renameOrThrow(e.path(), freeName(fs::path(dir) / "kept", e.path().filename().string()));
    } else {
      fs::remove_all(e.path());
    }
  }
  fs::remove(previous);
  // What was collected from the other spec's runs; the next collect writes this spec's.
  for (const char* stale : {"results.csv", "summary.json", "jobs.txt"})
    fs::remove(fs::path(dir) / stale);
  out << dir << ": another spec: " << reused << " case(s) of an unchanged scene kept with their "
      << "runs, " << (cases.size() - static_cast<std::size_t>(reused)) << " to make, " << dropped
      << (keep ? " moved to " + dir + "/kept/" : std::string(" removed")) << "\n";
}

// Whether DIR holds nothing but a study's lock (study/lock.hpp).
bool emptyButTheLock(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFile) return false;
  return true;
}

// --force: everything in DIR but the lock, which the study holding it keeps.
void removeAllButTheLock(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir)) {
    fs::remove(dir, ec);
  } else {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != kLockFile) fs::remove_all(e.path(), ec);
  }
  if (ec) throw IoError(dir + ": cannot remove: " + ec.message());
}

}  // namespace

std::vector<Case> prepare(const Spec& spec, const std::string& dir, const StudyOptions& o,
                          std::ostream& out) {
  // Every case's scene is checked before anything is made: a value bad in one combination fails
  // with nothing written.
  std::vector<Case> cases = expand(spec);
  for (const Case& c : cases) foam::requireFewSteps(c.scene, o.allowLong);
  const std::string specCopy = dir + "/study.dict";
  if (fs::exists(specCopy)) {
    if (o.force) {
      removeAllButTheLock(dir);
    } else if (readFile(specCopy) != spec.text) {
      adopt(cases, dir, o.keep, out);
      writeFileAtomic(specCopy, spec.text);  // last: a stopped adoption is made again
    }
  } else if (fs::exists(dir) && !(fs::is_directory(dir) && emptyButTheLock(dir))) {
    if (!o.force)
      throw UsageError(dir + ": exists and is not a study (no study.dict); --force replaces it");
    removeAllButTheLock(dir);
  }
  std::error_code ec;
  fs::create_directories(casesDir(dir), ec);
  if (ec) throw IoError(casesDir(dir) + ": cannot create: " + ec.message());
  if (!fs::exists(specCopy)) writeFileAtomic(specCopy, spec.text);
  for (const Case& c : cases) {
    const std::string path = casesDir(dir) + "/" + c.name;
    if (fs::exists(foam::sceneDictPath(path))) {
      if (readFile(foam::sceneDictPath(path)) != foam::sceneDictText(c.scene))
        throw InputError(foam::sceneDictPath(path) +
                         ": differs from the scene the spec gives this case; --force starts over");
      continue;
    }
    // Staged: a killed init leaves no half case.
    foam::writeCase(path, c.scene, true, o.allowLong);
  }
  return cases;
}

}  // namespace wctgv::study
