#include "scene/particle_format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "core/error.hpp"

namespace wctgv::particles {

const std::vector<FormatInfo>& formats() {
  static const std::vector<FormatInfo> table{
      {Format::Csv, "csv", {".csv"}, "a header line of names, a row per particle", true, true},
      {Format::Vtp, "vtp", {".vtp"}, "VTK XML PolyData", true, true, false, true},
      {Format::Vtu, "vtu", {".vtu"}, "VTK XML UnstructuredGrid", true, false, false, true},
      {Format::Vtk, "vtk", {".vtk"}, "legacy VTK", true, false, false, true},
      {Format::Pvd, "pvd", {".pvd"}, "a ParaView series of .vtp, .vtu or .vtk files", true},
      // .h5 is H5Part's extension and also a generic HDF5 one: --format pysph takes it as PySPH.
      {Format::H5Part, "h5part", {".h5part", ".h5"}, "H5Part steps (Step#k groups)", true, true},
      {Format::Pysph, "pysph", {".hdf5"}, "PySPH's HDF5 output", true},
      {Format::Npz,
       "npz",
       {".npz"},
       "PySPH's numpy output",
       false,
       false,
       false,
       false,
       // numpy.savez of Python dicts: the particle arrays are pickled objects inside the zip,
       // which only a Python unpickler reads.
       "PySPH's .npz output (pickled Python objects) is not read; run PySPH with h5py "
       "installed, which writes .hdf5"},
      {Format::Vti,
       "vti",
       {".vti"},
       "VTK ImageData cells",
       false,
       true,
       true,
       false,
       "VTK ImageData (.vti) is what the toolkit writes for mesh codes, not a particle file it "
       "reads"},
  };
  return table;
}

const FormatInfo& info(Format f) {
  static const FormatInfo automatic{Format::Auto, "auto", {}, "the format the extensions give"};
  for (const FormatInfo& i : formats())
    if (i.format == f) return i;
  return automatic;
}

Format parseFormat(const std::string& text, const std::string& what) {
  if (text == "auto") return Format::Auto;
  std::string list = "auto";
  for (const FormatInfo& f : formats()) {
    if (text == f.name) return f.format;
    list += std::string(", ") + f.name;
  }
  throw UsageError(what + ": expected " + list + ", got '" + text + "'");
}

std::string toString(Format f) {
  return info(f).name;
}

Format formatOfFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const FormatInfo& f : formats())
    for (const char* e : f.extensions)
      if (ext == e) return f.format;
  return Format::Auto;
}

std::string formatNames(bool (*keep)(const FormatInfo&), const char* last) {
  std::vector<const char*> names;
  for (const FormatInfo& f : formats())
    if (keep(f)) names.push_back(f.name);
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i)
    s += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + std::string(names[i]);
  return s;
}

std::string readExtensions() {
  std::string s;
  for (const FormatInfo& f : formats())
    if (f.read)
      for (const char* e : f.extensions) s += (s.empty() ? "" : ", ") + std::string(e);
  return s;
}

}  // namespace wctgv::particles
