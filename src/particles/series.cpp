#include "particles/series.hpp"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "particles/readers.hpp"

namespace wctgv::particles {
namespace {

// The last run of digits in the file's name without its extension ("taylor_green_00120" ->
// 120), the number most codes count their outputs by.
std::optional<int> numberInName(const std::string& file) {
  const std::string stem = fs::path(file).stem().string();
  std::size_t e = stem.size();
  while (e > 0 && !std::isdigit(static_cast<unsigned char>(stem[e - 1]))) --e;
  std::size_t b = e;
  while (b > 0 && std::isdigit(static_cast<unsigned char>(stem[b - 1]))) --b;
  if (b == e || e - b > 9) return std::nullopt;
  return std::stoi(stem.substr(b, e - b));
}

// PySPH's output files end in _N.hdf5 (its own rule: other .hdf5 and .npz files beside them are
// post-processing, such as results.npz).
bool isPysphOutput(const std::string& file) {
  const std::string stem = fs::path(file).stem().string();
  const std::size_t u = stem.rfind('_');
  return u != std::string::npos && u + 1 < stem.size() &&
         stem.find_first_not_of("0123456789", u + 1) == std::string::npos;
}

void addFile(const std::string& file, Format format, std::vector<Entry>& out) {
  if (format == Format::Pvd) {
    for (const PvdEntry& p : readPvd(readFile(file), file)) {
      const Format f = formatOfFile(p.file);
      if (!info(f).pvdDataSet) {
        std::vector<std::string> listed;
        for (const FormatInfo& g : formats())
          if (g.pvdDataSet) listed.push_back(g.extensions[0]);
        std::string list;
        for (std::size_t i = 0; i < listed.size(); ++i)
          list += (i == 0 ? "" : i + 1 == listed.size() ? " or " : ", ") + listed[i];
        throw InputError(file + ": DataSet file '" + p.file + "' is not a " + list + " file");
      }
      out.push_back(Entry{p.file, f, p.time, numberInName(p.file)});
    }
    return;
  }
  if (format == Format::H5Part) {
    for (const H5PartStep& s : h5partSteps(file)) out.push_back(Entry{file, format, s.time, s.step});
    return;
  }
  out.push_back(Entry{file, format, std::nullopt, numberInName(file)});
}

std::string formatList(const std::set<Format>& formats) {
  std::string s;
  for (Format f : formats) s += (s.empty() ? "" : ", ") + toString(f);
  return s;
}

// The files of one format among `files` (a directory's or a pattern's): `format` where given,
// else the one format they share.
std::vector<std::pair<std::string, Format>> pick(const std::string& path,
                                                 const std::vector<std::string>& files,
                                                 Format format, bool directory) {
  std::vector<std::pair<std::string, Format>> known;
  bool pysph = false;
  for (const std::string& f : files) {
    Format g = formatOfFile(f);
    if (g == Format::Auto || info(g).cells) {
      if (directory && fs::path(f).extension() == ".info") pysph = true;
      continue;
    }
    if (g == Format::Pysph || g == Format::Npz) {
      if (!isPysphOutput(f)) continue;
      pysph = true;
    }
    // .h5 is H5Part's extension and also a generic HDF5 one: --format pysph takes it as PySPH.
    if (format == Format::Pysph && g == Format::H5Part) g = Format::Pysph;
    known.emplace_back(f, g);
  }
  if (format == Format::Auto && directory) {
    std::set<Format> present;
    for (const auto& [f, g] : known) present.insert(g);
    if (pysph && (present.count(Format::Pysph) || present.count(Format::Npz)))
      format = present.count(Format::Pysph) ? Format::Pysph : Format::Npz;
    else if (present.count(Format::Pvd))
      format = Format::Pvd;  // the collection of the .vtp files beside it, with their times
    else if (present.size() > 1)
      throw UsageError(path + ": particle files of several formats (" + formatList(present) +
                       "): give the format");
  }
  std::vector<std::pair<std::string, Format>> chosen;
  std::set<Format> present;
  for (const auto& [f, g] : known)
    if (format == Format::Auto || g == format || (format == Format::Vtp && g == Format::Vtu) ||
        (format == Format::Vtu && g == Format::Vtp)) {
      chosen.emplace_back(f, format == Format::Auto ? g : format);
      present.insert(g);
    }
  if (format == Format::Auto && present.size() > 1)
    throw UsageError(path + ": particle files of several formats (" + formatList(present) +
                     "): give the format");
  if (format == Format::Pvd && chosen.size() > 1)
    throw UsageError(path + ": " + std::to_string(chosen.size()) +
                     " .pvd files: name the one to read");
  if (chosen.empty())
    throw InputError(path + ": no particle files" +
                     (format == Format::Auto ? " (" + readExtensions() + ")"
                                             : " of format " + toString(format)));
  return chosen;
}

}  // namespace

std::vector<Entry> findSeries(const std::string& path, Format format) {
  std::vector<Entry> entries;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(path, ec))
      if (e.is_regular_file(ec)) files.push_back(e.path().string());
    if (ec) throw IoError(path + ": cannot list the directory (" + ec.message() + ")");
    for (const auto& [f, g] : pick(path, files, format, true)) addFile(f, g, entries);
  } else if (fs::exists(path, ec)) {
    Format f = format == Format::Auto ? formatOfFile(path) : format;
    if (f == Format::Auto)
      throw UsageError(path + ": the extension names no particle format (" + readExtensions() +
                       "): give the format");
    addFile(path, f, entries);
  } else if (path.find_first_of("*?[") != std::string::npos) {
    glob_t g{};
    const int rc = ::glob(path.c_str(), 0, nullptr, &g);
    std::vector<std::string> files;
    if (rc == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i)
        if (fs::is_regular_file(g.gl_pathv[i], ec)) files.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (files.empty()) throw IoError(path + ": no file matches the pattern");
    for (const auto& [f, fm] : pick(path, files, format, false)) addFile(f, fm, entries);
  } else {
    throw IoError(path + ": no such file or directory");
  }
  const bool timed = std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return e.time.has_value(); });
  const bool numbered = std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return e.step.has_value(); });
  std::stable_sort(entries.begin(), entries.end(), [&](const Entry& a, const Entry& b) {
    if (timed && *a.time != *b.time) return *a.time < *b.time;
    if (numbered && *a.step != *b.step) return *a.step < *b.step;
    return a.file < b.file;
  });
  return entries;
}

Frame readEntry(const Entry& entry, const std::string& particleArray) {
  Frame f = entry.format == Format::H5Part && entry.step
                ? readH5PartStep(entry.file, *entry.step)
                : readFrame(entry.file, entry.format, particleArray);
  if (entry.time) f.time = entry.time;
  return f;
}

}  // namespace wctgv::particles
