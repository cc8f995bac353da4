// The particle file formats of other codes, in one table: a format's name (--format,
// external.state, external.format), its extensions, what it holds, whether the toolkit reads it
// (particles/readers.hpp, particles/series.hpp) and writes it (particles/writers.hpp). Every
// list of names or extensions in a message, a help text or a check is made from it. Here, in the
// scene layer, because a scene's external block names formats and the particles layer that reads
// and writes them sits above it. A new format is a row here and its reader (or writer).
#pragma once

#include <string>
#include <vector>

namespace wctgv::particles {

enum class Format { Auto, Csv, Vtp, Vtu, Vtk, Pvd, H5Part, Pysph, Npz, Vti };

struct FormatInfo {
  Format format;
  const char* name;
  std::vector<const char*> extensions;  // lower case, with the dot; the first one a written file's
  const char* holds;                    // one phrase, for messages
  bool read = false;                    // readFrame or a series reads it
  bool written = false;                 // writeFrame writes it
  bool cells = false;                   // a mesh's cells, not particles
  bool pvdDataSet = false;              // a .pvd may list it
  const char* notRead = "";             // why it is not read, where it is not
};

// Every format but Auto, in the order lists name them.
const std::vector<FormatInfo>& formats();
const FormatInfo& info(Format f);  // Auto: a row of its own, "auto"

// "csv", "vtp", ... or "auto": UsageError "WHAT: expected auto, csv, ..., got 'X'" otherwise.
Format parseFormat(const std::string& text, const std::string& what);
std::string toString(Format f);
// From the extension (any case); Auto when it is none of the table's.
Format formatOfFile(const std::string& path);

// The names of the formats `keep` takes, "a, b, c", or with `last` " or ": "a, b or c".
std::string formatNames(bool (*keep)(const FormatInfo&), const char* last = ", ");
// The extensions of the formats read: ".csv, .vtp, ..., .hdf5".
std::string readExtensions();

inline bool isRead(const FormatInfo& f) {
  return f.read;
}
inline bool isWritten(const FormatInfo& f) {
  return f.written;
}
inline bool isWrittenParticles(const FormatInfo& f) {
  return f.written && !f.cells;
}

}  // namespace wctgv::particles
