#include "particles/format.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace wctgv::particles {
namespace {

const std::vector<std::pair<Format, const char*>>& names() {
  static const std::vector<std::pair<Format, const char*>> all{
      {Format::Auto, "auto"},     {Format::Csv, "csv"},     {Format::Vtp, "vtp"},
      {Format::Vtu, "vtu"},       {Format::Vtk, "vtk"},     {Format::Pvd, "pvd"},
      {Format::H5Part, "h5part"}, {Format::Pysph, "pysph"}, {Format::Npz, "npz"},
      {Format::Vti, "vti"}};
  return all;
}

}  // namespace

Format parseFormat(const std::string& text, const std::string& what) {
  std::string list;
  for (const auto& [f, name] : names()) {
    if (text == name) return f;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  throw UsageError(what + ": expected " + list + ", got '" + text + "'");
}

std::string toString(Format f) {
  for (const auto& [g, name] : names())
    if (g == f) return name;
  return "?";
}

Format formatOfFile(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".csv") return Format::Csv;
  if (ext == ".vtp") return Format::Vtp;
  if (ext == ".vtu") return Format::Vtu;
  if (ext == ".vtk") return Format::Vtk;
  if (ext == ".pvd") return Format::Pvd;
  if (ext == ".h5part" || ext == ".h5") return Format::H5Part;
  if (ext == ".hdf5") return Format::Pysph;
  if (ext == ".npz") return Format::Npz;
  if (ext == ".vti") return Format::Vti;
  return Format::Auto;
}

}  // namespace wctgv::particles
