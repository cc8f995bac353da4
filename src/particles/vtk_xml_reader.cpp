// VTK's XML PolyData and UnstructuredGrid files (.vtp, .vtu) without VTK: ascii, binary (base64)
// and appended (raw or base64) data, zlib-compressed or not. Only what a particle reader needs:
// point coordinates, point data, and the TimeValue field data; the cells are skipped.
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"
#include "particles/readers.hpp"
#include "particles/vtk_binary.hpp"
#include "particles/vtk_values.hpp"
#include "particles/xml_scanner.hpp"

namespace wctgv::particles {
namespace {

using namespace vtk;

struct XmlContext {
  const std::string& text;
  const XmlScanner& xml;
  BinaryLayout layout;
  std::size_t appended = std::string::npos;  // first byte after AppendedData's '_'
  bool appendedBase64 = false;
};

struct ArrayRef {
  Tag tag;
  std::size_t contentBegin = 0, contentEnd = 0;  // inline data
};

// The values of one DataArray: `tuples` x its NumberOfComponents.
Array decodeArray(const XmlContext& c, const ArrayRef& a, std::size_t tuples) {
  const Tag& t = a.tag;
  const std::string name = attr(t, "Name", "?");
  auto fail = [&](const std::string& what) -> void {
    c.xml.fail(t.begin, "DataArray '" + printable(name) + "': " + what);
  };
  Array out;
  out.components = static_cast<int>(countAttr(c.xml, t, "NumberOfComponents", 1, false));
  if (out.components < 1 || out.components > 1024)
    fail("NumberOfComponents=" + std::to_string(out.components) + ", expected 1 to 1024");
  const std::string typeName = attr(t, "type");
  const auto type = xmlType(typeName);
  if (!type)
    fail("type '" + printable(typeName) +
         "', expected Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float32 or "
         "Float64");
  const std::size_t count = tuples * static_cast<std::size_t>(out.components);
  const std::string format = attr(t, "format", "ascii");
  if (format == "ascii") {
    if (count > a.contentEnd - a.contentBegin)
      fail(std::to_string(count) + " values expected in " +
           std::to_string(a.contentEnd - a.contentBegin) + " characters");
    asciiValues(c.text.data() + a.contentBegin, c.text.data() + a.contentEnd, count, out.values,
                fail);
    return out;
  }
  std::size_t begin = a.contentBegin, end = a.contentEnd;
  bool base64 = true;
  if (format == "appended") {
    if (c.appended == std::string::npos) fail("format=\"appended\" but no <AppendedData>");
    const std::size_t offset = countAttr(c.xml, t, "offset", 0, true);
    if (offset > c.text.size() - c.appended)
      fail("offset " + std::to_string(offset) + " past the end of the appended data");
    begin = c.appended + offset;
    end = c.text.size();
    base64 = c.appendedBase64;
  } else if (format != "binary") {
    fail("format '" + printable(format) + "', expected ascii, binary or appended");
  }
  BinaryData data(c.text.data() + begin, c.text.data() + end, base64, c.layout, fail);
  const std::string expected =
      std::to_string(tuples) + " x " + std::to_string(out.components) + " " + typeName;
  convert(data.values(count * static_cast<std::size_t>(type->size), expected), count, *type,
          c.layout.big, out.values);
  return out;
}

}  // namespace

Frame readVtkXml(const std::string& text, const std::string& file) {
  XmlScanner xml(text, file);
  XmlContext c{text, xml, {}};
  Tag tag;
  // Where each DataArray sits: 'P' point data, 'X' points, 'F' field data, '-' anything else.
  struct Found {
    char where;
    ArrayRef ref;
    std::size_t tuples;
  };
  std::vector<Found> found;
  std::vector<std::string> open;
  std::size_t points = 0;
  std::vector<std::size_t> pieces;
  bool root = false;
  std::string dataset;
  while (xml.next(tag)) {
    if (tag.closing) {
      if (open.empty() || open.back() != tag.name)
        xml.fail(tag.begin, "</" + printable(tag.name) + "> closes " +
                                (open.empty() ? std::string("nothing") : "<" + open.back() + ">"));
      open.pop_back();
      continue;
    }
    if (!root) {
      if (tag.name != "VTKFile")
        xml.fail(tag.begin, "expected <VTKFile>, found <" + printable(tag.name) + ">");
      root = true;
      dataset = attr(tag, "type");
      if (dataset != "PolyData" && dataset != "UnstructuredGrid")
        xml.fail(tag.begin, "VTKFile type '" + printable(dataset) +
                                "' is not read (expected PolyData or UnstructuredGrid)");
      const std::string order = attr(tag, "byte_order", "LittleEndian");
      if (order != "LittleEndian" && order != "BigEndian")
        xml.fail(tag.begin,
                 "byte_order '" + printable(order) + "', expected LittleEndian or BigEndian");
      c.layout.big = order == "BigEndian";
      const std::string header = attr(tag, "header_type", "UInt32");
      if (header != "UInt32" && header != "UInt64")
        xml.fail(tag.begin, "header_type '" + printable(header) + "', expected UInt32 or UInt64");
      c.layout.headerSize = header == "UInt32" ? 4 : 8;
      const std::string compressor = attr(tag, "compressor");
      if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
        xml.fail(tag.begin, "compressor '" + printable(compressor) +
                                "' is not read (only vtkZLibDataCompressor)");
      c.layout.zlib = !compressor.empty();
      if (!tag.selfClosing) open.push_back(tag.name);
      continue;
    }
    if (tag.name == "AppendedData") {
      const std::string encoding = attr(tag, "encoding", "raw");
      if (encoding != "raw" && encoding != "base64")
        xml.fail(tag.begin,
                 "AppendedData encoding '" + printable(encoding) + "', expected raw or base64");
      c.appendedBase64 = encoding == "base64";
      std::size_t u = tag.end;
      while (u < text.size() && isSpace(text[u])) ++u;
      if (u >= text.size() || text[u] != '_')
        xml.fail(tag.end, "expected '_' to start the appended data");
      c.appended = u + 1;
      break;  // raw bytes follow: no more tags to look for
    }
    if (tag.name == "Piece") {
      pieces.push_back(countAttr(xml, tag, "NumberOfPoints", 0, true));
      points += pieces.back();
    } else if (tag.name == "DataArray") {
      if (pieces.empty() && (open.empty() || open.back() != "FieldData"))
        xml.fail(tag.begin, "<DataArray> outside a <Piece>");
      Found f{'-', ArrayRef{tag, tag.end, tag.end}, pieces.empty() ? 0 : pieces.back()};
      const std::string parent = open.empty() ? "" : open.back();
      if (parent == "PointData")
        f.where = 'P';
      else if (parent == "Points")
        f.where = 'X';
      else if (parent == "FieldData")
        f.where = 'F';
      if (f.where == 'F') f.tuples = countAttr(xml, tag, "NumberOfTuples", 1, false);
      if (!tag.selfClosing) {
        const std::size_t e = text.find('<', tag.end);
        f.ref.contentEnd = e == std::string::npos ? text.size() : e;
      }
      if (f.where != '-') found.push_back(std::move(f));
    }
    if (!tag.selfClosing) open.push_back(tag.name);
  }
  if (!root) throw InputError(file + ": no <VTKFile> element (not a VTK XML file)");
  if (pieces.empty()) throw InputError(file + ": no <Piece> in the " + dataset);

  Frame frame;
  frame.source = file;
  frame.count = points;
  for (const Found& f : found) {
    const std::string name = attr(f.ref.tag, "Name");
    if (f.where == 'F') {
      if (name == "TimeValue" && xmlType(attr(f.ref.tag, "type"))) {
        const Array a = decodeArray(c, f.ref, f.tuples);
        if (a.values.empty()) xml.fail(f.ref.tag.begin, "DataArray 'TimeValue' is empty");
        frame.time = a.values[0];
      }
      continue;
    }
    const std::string key = f.where == 'X' ? "Points" : name;
    if (key.empty()) xml.fail(f.ref.tag.begin, "a point DataArray without a Name");
    Array a = decodeArray(c, f.ref, f.tuples);
    auto it = frame.arrays.find(key);
    if (it == frame.arrays.end()) {
      frame.arrays.emplace(key, std::move(a));
    } else {
      // Several pieces: one particle set, the pieces' arrays one after another.
      if (it->second.components != a.components)
        xml.fail(f.ref.tag.begin, "DataArray '" + printable(key) +
                                      "': " + std::to_string(a.components) + " components here, " +
                                      std::to_string(it->second.components) + " in a piece above");
      it->second.values.insert(it->second.values.end(), a.values.begin(), a.values.end());
    }
  }
  for (const auto& [name, a] : frame.arrays)
    if (a.values.size() != points * static_cast<std::size_t>(a.components))
      throw InputError(file + ": array '" + name + "' is not in every piece (" +
                       std::to_string(a.values.size() / static_cast<std::size_t>(a.components)) +
                       " of " + std::to_string(points) + " points)");
  if (frame.arrays.find("Points") == frame.arrays.end())
    throw InputError(file + ": no <Points> (the particle positions)");
  return frame;
}

}  // namespace wctgv::particles
