// ParaView's collection files (.pvd): the list of a series' files and their times, as the
// particle series (particles/series.hpp) reads one. One part a timestep: a series split in parts
// is refused, not half read.
#include <charconv>
#include <filesystem>
#include <map>

#include "core/error.hpp"
#include "core/text.hpp"
#include "particles/readers.hpp"
#include "particles/xml_scanner.hpp"

namespace wctgv::particles {

using vtk::attr;

std::vector<PvdEntry> readPvd(const std::string& text, const std::string& file) {
  vtk::XmlScanner xml(text, file);
  vtk::Tag tag;
  std::vector<PvdEntry> entries;
  bool root = false;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  std::map<double, std::string> parts;
  while (xml.next(tag)) {
    if (tag.closing) continue;
    if (!root) {
      if (tag.name != "VTKFile" || attr(tag, "type") != "Collection")
        xml.fail(tag.begin, "expected <VTKFile type=\"Collection\">, found <" +
                                printable(tag.name) + " type=\"" + printable(attr(tag, "type")) +
                                "\">");
      root = true;
      continue;
    }
    if (tag.name != "DataSet") continue;
    const auto f = tag.attrs.find("file");
    if (f == tag.attrs.end() || f->second.empty())
      xml.fail(tag.begin, "<DataSet> without its file attribute");
    PvdEntry e;
    const std::filesystem::path p(f->second);
    e.file = (p.is_absolute() ? p : dir / p).lexically_normal().string();
    const auto ts = tag.attrs.find("timestep");
    if (ts != tag.attrs.end()) {
      const std::string& s = ts->second;
      double t = 0.0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), t);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size())
        xml.fail(tag.begin, "<DataSet timestep=\"" + printable(s) + "\">: expected a number");
      e.time = t;
      if (const auto [it, fresh] = parts.emplace(t, e.file); !fresh)
        xml.fail(tag.begin, "timestep " + s + " twice (" + it->second + " and " + e.file +
                                "): a series of several parts is not read");
    }
    entries.push_back(std::move(e));
  }
  if (!root) throw InputError(file + ": no <VTKFile type=\"Collection\"> (not a .pvd file)");
  if (entries.empty()) throw InputError(file + ": no <DataSet> in the collection");
  return entries;
}

}  // namespace wctgv::particles
