// Readers of other codes' particle files into a Frame (particles/frame.hpp), one per format of
// particles/format.hpp. Every array keeps the file's own name; particles/fields.hpp finds the
// toolkit's fields among them. A bad file is one InputError line naming the file and what was
// expected vs found; a file that cannot be opened is an IoError.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "particles/format.hpp"
#include "particles/frame.hpp"

namespace wctgv::particles {

// One file. `format` Auto: from the extension (UsageError when it gives none). `particleArray`
// picks one of a PySPH file's particle arrays (default: the only one, else "fluid"). H5Part files
// with several steps are read through readH5PartStep (particles/series.hpp does), Pvd through
// readPvd; both are InputErrors here.
Frame readFrame(const std::string& file, Format format, const std::string& particleArray = "");

// Each format alone, for the series and for tests. `text` readers take the file's bytes and name.
Frame readCsv(const std::string& text, const std::string& file);
Frame readVtkXml(const std::string& text, const std::string& file);  // .vtp and .vtu
Frame readLegacyVtk(const std::string& text, const std::string& file);
Frame readPysph(const std::string& file, const std::string& particleArray = "");

struct PvdEntry {
  std::string file;  // as the .pvd gives it, made relative to the .pvd's directory
  std::optional<double> time;
};
std::vector<PvdEntry> readPvd(const std::string& text, const std::string& file);

struct H5PartStep {
  int step = 0;  // k of the group "Step#k"
  std::optional<double> time;
};
std::vector<H5PartStep> h5partSteps(const std::string& file);  // sorted by k
Frame readH5PartStep(const std::string& file, int step);

}  // namespace wctgv::particles
