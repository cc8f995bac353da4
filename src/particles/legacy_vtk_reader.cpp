// The legacy VTK format (.vtk): ASCII and big-endian BINARY, POLYDATA and UNSTRUCTURED_GRID,
// versions up to 5.1 (OFFSETS/CONNECTIVITY cells, METADATA blocks). Only what a particle reader
// needs: the POINTS, the point data, and a TimeValue FIELD of the dataset; cells and cell data
// are read past.
#include <cctype>
#include <charconv>
#include <string_view>

#include "core/error.hpp"
#include "core/text.hpp"
#include "particles/readers.hpp"
#include "particles/vtk_values.hpp"

namespace wctgv::particles {
namespace {

using namespace vtk;

class Legacy {
 public:
  Legacy(const std::string& text, const std::string& file) : t_(text), file_(file) {}

  Frame read() {
    Frame frame;
    frame.source = file_;
    std::string_view first = line();
    if (first.rfind("# vtk DataFile Version", 0) != 0)
      fail("expected '# vtk DataFile Version x.y', found '" + printable(first) + "'");
    line();  // the title
    const std::string_view mode = trimmed(line());
    if (mode == "BINARY")
      binary_ = true;
    else if (mode != "ASCII")
      fail("expected ASCII or BINARY, found '" + printable(mode) + "'");
    std::string w = word();
    if (w != "DATASET") fail("expected DATASET, found '" + printable(w) + "'");
    const std::string dataset = word();
    if (dataset != "POLYDATA" && dataset != "UNSTRUCTURED_GRID")
      fail("DATASET " + printable(dataset) +
           " is not read (expected POLYDATA or UNSTRUCTURED_GRID)");
    bool havePoints = false;
    std::size_t cells = 0;
    char context = 'D';  // D dataset (field data), P point data, C cell data
    std::vector<double> scratch;
    while (!(w = word()).empty()) {
      if (w == "POINTS") {
        if (havePoints) fail("POINTS twice");
        frame.count = number("the number of points");
        Array a{3, {}};
        values(word(), frame.count * 3, a.values);
        frame.arrays["Points"] = std::move(a);
        havePoints = true;
      } else if (w == "VERTICES" || w == "LINES" || w == "POLYGONS" || w == "TRIANGLE_STRIPS" ||
                 w == "CELLS") {
        const std::size_t n = number("the number of cells");
        const std::size_t size = number("the cell list size");
        if (w == "CELLS")
          cells = n;
        else
          cells += n;
        skipCells(n, size, scratch);
      } else if (w == "CELL_TYPES") {
        values("int", number("the number of cell types"), scratch);
      } else if (w == "POINT_DATA" || w == "CELL_DATA") {
        const std::size_t n = number("the number of tuples");
        const std::size_t expected = w == "POINT_DATA" ? frame.count : cells;
        if (n != expected)
          fail(w + " " + std::to_string(n) + ", expected " + std::to_string(expected) +
               (w == "POINT_DATA" ? " (the POINTS)" : " (the cells)"));
        context = w == "POINT_DATA" ? 'P' : 'C';
      } else if (w == "SCALARS" || w == "VECTORS" || w == "NORMALS" || w == "TENSORS" ||
                 w == "TEXTURE_COORDINATES" || w == "COLOR_SCALARS") {
        if (context == 'D') fail(w + " before POINT_DATA or CELL_DATA");
        const std::string name = word();
        int comps = w == "VECTORS" || w == "NORMALS" ? 3 : w == "TENSORS" ? 9 : 1;
        std::string type = "float";
        if (w == "TEXTURE_COORDINATES" || w == "COLOR_SCALARS") {
          comps = static_cast<int>(number("the number of components"));
          if (w == "TEXTURE_COORDINATES")
            type = word();
          else
            type = binary_ ? "unsigned_char" : "float";
        } else {
          type = word();
        }
        if (w == "SCALARS") {
          // Optional number of components, then LOOKUP_TABLE (optional in practice).
          const std::size_t save = pos_;
          const std::string next = word();
          if (!next.empty() && std::isdigit(static_cast<unsigned char>(next[0]))) {
            pos_ = save;
            comps = static_cast<int>(number("the number of components"));
          } else {
            pos_ = save;
          }
          const std::size_t save2 = pos_;
          if (word() == "LOOKUP_TABLE")
            word();
          else
            pos_ = save2;
        }
        if (comps < 1 || comps > 1024) fail("a component count of " + std::to_string(comps));
        const std::size_t n = context == 'P' ? frame.count : cells;
        Array a{comps, {}};
        values(type, n * static_cast<std::size_t>(comps), a.values);
        if (context == 'P') add(frame, name, std::move(a));
      } else if (w == "LOOKUP_TABLE") {
        word();
        const std::size_t n = number("the table size");
        values(binary_ ? "unsigned_char" : "float", n * 4, scratch);
      } else if (w == "FIELD") {
        word();
        const std::size_t arrays = number("the number of arrays");
        for (std::size_t k = 0; k < arrays; ++k) {
          std::string name = word();
          while (name == "METADATA") {
            skipMetadata();
            name = word();
          }
          if (name == "NULL_ARRAY") continue;
          if (name.empty()) fail("FIELD ends after " + std::to_string(k) + " arrays");
          const std::size_t comps = number("the number of components");
          const std::size_t tuples = number("the number of tuples");
          if (comps < 1 || comps > 1024) fail("a component count of " + std::to_string(comps));
          const std::string type = word();
          Array a{static_cast<int>(comps), {}};
          if (tuples > t_.size() || comps * tuples > t_.size())
            fail("FIELD array '" + printable(name) + "': " + std::to_string(tuples) +
                 " tuples, more than the file can hold");
          values(type, comps * tuples, a.values);
          if (context == 'D' && name == "TimeValue" && !a.values.empty()) frame.time = a.values[0];
          if (context == 'P') {
            if (tuples != frame.count)
              fail("FIELD array '" + printable(name) + "': " + std::to_string(tuples) +
                   " tuples, expected " + std::to_string(frame.count) + " (the POINTS)");
            add(frame, name, std::move(a));
          }
        }
      } else if (w == "METADATA") {
        skipMetadata();
      } else {
        fail("unexpected '" + printable(w) +
             "' (expected POINTS, cells, POINT_DATA, CELL_DATA, SCALARS, VECTORS or FIELD)");
      }
    }
    if (!havePoints) throw InputError(file_ + ": no POINTS (the particle positions)");
    return frame;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, lineAt(t_, token_), what);
  }
  // VTK 5.1's METADATA block (component names, information keys) ends at a blank line.
  void skipMetadata() {
    line();
    while (pos_ < t_.size() && !trimmed(line()).empty()) {
    }
  }
  static std::string_view trimmed(std::string_view s) {
    while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
    while (!s.empty() && isSpace(s.back())) s.remove_suffix(1);
    return s;
  }
  std::string_view line() {
    token_ = pos_;
    const std::size_t e = t_.find('\n', pos_);
    const std::size_t stop = e == std::string::npos ? t_.size() : e;
    std::string_view l(t_.data() + pos_, stop - pos_);
    pos_ = e == std::string::npos ? t_.size() : e + 1;
    return l;
  }
  std::string word() {
    while (pos_ < t_.size() && isSpace(t_[pos_])) ++pos_;
    const std::size_t b = pos_;
    token_ = b;
    while (pos_ < t_.size() && !isSpace(t_[pos_])) ++pos_;
    return t_.substr(b, pos_ - b);
  }
  std::size_t number(const char* what) {
    const std::string w = word();
    const auto v = countOf(w);
    if (!v) fail(std::string("expected ") + what + ", found '" + printable(w) + "'");
    return *v;
  }
  void add(Frame& frame, const std::string& name, Array a) {
    if (name.empty()) fail("an array without a name");
    if (!frame.arrays.emplace(name, std::move(a)).second)
      fail("array '" + printable(name) + "' twice");
  }
  void skipCells(std::size_t n, std::size_t size, std::vector<double>& scratch) {
    const std::size_t save = pos_;
    if (word() == "OFFSETS") {  // VTK 5.1: offsets and connectivity, each with its type
      values(word(), n, scratch);
      if (word() != "CONNECTIVITY") fail("expected CONNECTIVITY after the OFFSETS");
      values(word(), size, scratch);
      return;
    }
    pos_ = save;
    values("int", size, scratch);
  }
  // `count` values of `type` at the cursor: text numbers, or big-endian bytes from the next line.
  void values(const std::string& typeName, std::size_t count, std::vector<double>& out) {
    const auto type = legacyType(typeName);
    if (!type)
      fail("data type '" + printable(typeName) +
           "' (expected float, double, int, long, short, char or their unsigned_ forms)");
    if (!binary_) {
      if (count > (t_.size() - pos_) / 2 + 1)
        fail(std::to_string(count) + " values expected, the file ends first");
      out.clear();
      out.reserve(count);
      const char* p = t_.data() + pos_;
      const char* const end = t_.data() + t_.size();
      for (std::size_t i = 0; i < count; ++i) {
        while (p < end && isSpace(*p)) ++p;
        if (p < end && *p == '+') ++p;
        double v = 0.0;
        const auto r = std::from_chars(p, end, v);
        pos_ = token_ = static_cast<std::size_t>(p - t_.data());
        if (p == end)
          fail(std::to_string(i) + " of " + std::to_string(count) +
               " values, then the end of the file");
        if ((r.ec != std::errc() && r.ec != std::errc::result_out_of_range) ||
            (r.ptr < end && !isSpace(*r.ptr))) {
          const char* stop = p;
          while (stop < end && !isSpace(*stop)) ++stop;
          fail("expected a number (value " + std::to_string(i + 1) + " of " +
               std::to_string(count) + "), found '" +
               printable(std::string_view(p, static_cast<std::size_t>(stop - p))) + "'");
        }
        out.push_back(v);
        p = r.ptr;
      }
      pos_ = static_cast<std::size_t>(p - t_.data());
      return;
    }
    // The data starts on the line after its keyword line.
    const std::size_t e = t_.find('\n', pos_);
    if (e == std::string::npos) fail("binary data expected after this line, the file ends");
    pos_ = e + 1;
    const std::size_t bytes = count * static_cast<std::size_t>(type->size);
    if (count > t_.size() || bytes > t_.size() - pos_)
      fail("truncated: " + std::to_string(count) + " " + typeName + " values (" +
           std::to_string(bytes) + " bytes) expected, " + std::to_string(t_.size() - pos_) +
           " bytes left");
    convert(reinterpret_cast<const unsigned char*>(t_.data() + pos_), count, *type, true, out);
    pos_ += bytes;
  }

  const std::string& t_;
  const std::string& file_;
  std::size_t pos_ = 0, token_ = 0;  // the cursor, and where the token a message names starts
  bool binary_ = false;
};

}  // namespace

Frame readLegacyVtk(const std::string& text, const std::string& file) {
  return Legacy(text, file).read();
}

}  // namespace wctgv::particles
