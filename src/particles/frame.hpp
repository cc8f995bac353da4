// What another code wrote (or what the toolkit hands it): one time of particles, or of cells
// taken as points, as named arrays the way the file names them. Readers (particles/readers.hpp)
// fill it from CSV, VTK, H5Part and PySPH files, writers (particles/writers.hpp) write it, and
// resolveFields (particles/fields.hpp) finds the toolkit's x, y, u, v, p, rho, mass, volume in
// it, so a new format is one reader and one writer, never a new measurement.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wctgv::particles {

// n tuples of `components` values, tuple-major (x0 y0 z0 x1 y1 z1 ...).
struct Array {
  int components = 1;
  std::vector<double> values;
};

struct Frame {
  std::string source;          // the file (and step or particle array) it came from, for messages
  std::optional<double> time;  // the time the file itself gives, in the file's units
  std::size_t count = 0;       // particles (tuples of every array)
  // By the file's own names; VTK's point coordinates are "Points" (3 components).
  std::map<std::string, Array> arrays;
};

}  // namespace wctgv::particles
