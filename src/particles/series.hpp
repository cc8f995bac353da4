// A series of particle files as another code leaves it: a directory (PySPH's output directory
// among them), a .pvd, a glob pattern, or one file (an H5Part file is one entry per step), in
// time order.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "particles/format.hpp"
#include "particles/frame.hpp"

namespace wctgv::particles {

struct Entry {
  std::string file;
  Format format = Format::Auto;  // never Auto once found
  std::optional<double> time;    // where the series itself gives it (.pvd timestep, H5Part step)
  std::optional<int> step;       // H5Part's Step#k, PySPH's iteration N of NAME_N.hdf5, else the
                                 // number in the file's name
};

// Sorted by time where every entry has one, else by step where every entry has one, else by
// name. `format` Auto: from the extensions (UsageError naming them when a directory or pattern
// mixes several). InputError when nothing is found, IoError when PATH does not exist.
std::vector<Entry> findSeries(const std::string& path, Format format = Format::Auto);

// The entry's frame; its time the series' (the .pvd's timestep) where given, else the file's.
Frame readEntry(const Entry& entry, const std::string& particleArray = "");

}  // namespace wctgv::particles
