// The particle file formats of other codes that particles/readers.hpp reads, as a user names
// them (--format) and as a file's extension gives them.
#pragma once

#include <string>

namespace wctgv::particles {

enum class Format { Auto, Csv, Vtp, Vtu, Vtk, Pvd, H5Part, Pysph, Npz, Vti };

// "csv", "vtp", ...: UsageError "WHAT: expected auto, csv, ..., got 'X'" otherwise.
Format parseFormat(const std::string& text, const std::string& what);
std::string toString(Format f);
// From the extension (.csv .vtp .vtu .vtk .pvd .h5part/.h5 .hdf5 .npz .vti, any case); Auto when
// none of them.
Format formatOfFile(const std::string& path);

}  // namespace wctgv::particles
