// VTK's own formats without VTK: the XML PolyData and UnstructuredGrid files (.vtp, .vtu) with
// their ascii, binary (base64) and appended (raw or base64) data, zlib-compressed or not, the
// .pvd collection that lists a series of them, and the legacy .vtk (ASCII and big-endian
// BINARY). Only what a particle reader needs: point coordinates, point data, and the TimeValue
// field data; the cells are skipped.
#include <zlib.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string_view>

#include "core/error.hpp"
#include "core/text.hpp"
#include "particles/readers.hpp"

namespace wctgv::particles {
namespace {

long lineAt(const std::string& text, std::size_t pos) {
  pos = std::min(pos, text.size());
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

// ---- numbers of every VTK type, as doubles -------------------------------------------------

enum class Kind { Int, UInt, Float };
struct Type {
  Kind kind;
  int size;
};

std::optional<Type> xmlType(const std::string& t) {
  static const std::map<std::string, Type> types{
      {"Int8", {Kind::Int, 1}},     {"UInt8", {Kind::UInt, 1}},   {"Int16", {Kind::Int, 2}},
      {"UInt16", {Kind::UInt, 2}},  {"Int32", {Kind::Int, 4}},    {"UInt32", {Kind::UInt, 4}},
      {"Int64", {Kind::Int, 8}},    {"UInt64", {Kind::UInt, 8}},  {"Float32", {Kind::Float, 4}},
      {"Float64", {Kind::Float, 8}}};
  const auto it = types.find(t);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

std::optional<Type> legacyType(std::string t) {
  std::transform(t.begin(), t.end(), t.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, Type> types{
      {"char", {Kind::Int, 1}},          {"unsigned_char", {Kind::UInt, 1}},
      {"short", {Kind::Int, 2}},         {"unsigned_short", {Kind::UInt, 2}},
      {"int", {Kind::Int, 4}},           {"unsigned_int", {Kind::UInt, 4}},
      {"long", {Kind::Int, 8}},          {"unsigned_long", {Kind::UInt, 8}},
      {"vtktypeint64", {Kind::Int, 8}},  {"vtktypeuint64", {Kind::UInt, 8}},
      {"vtkidtype", {Kind::Int, 8}},     {"float", {Kind::Float, 4}},
      {"double", {Kind::Float, 8}}};
  const auto it = types.find(t);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

template <class T>
T loadAs(const unsigned char* p, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if (swap) std::reverse(b, b + sizeof(T));
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

template <class T>
double load(const unsigned char* p, bool swap) {
  return static_cast<double>(loadAs<T>(p, swap));
}

constexpr bool hostLittle() {
  return true;  // x86-64 and arm64 Linux, the only hosts the toolkit builds on
}

// `count` values of `type` from `bytes` (byte order: little-endian unless `big`).
void convert(const unsigned char* bytes, std::size_t count, Type type, bool big,
             std::vector<double>& out) {
  const bool swap = big == hostLittle();
  out.resize(count);
  if (type.kind == Kind::Float && type.size == 8 && !swap) {
    std::memcpy(out.data(), bytes, count * 8);
    return;
  }
  for (std::size_t i = 0; i < count; ++i) {
    const unsigned char* p = bytes + i * static_cast<std::size_t>(type.size);
    double v = 0.0;
    switch (type.kind) {
      case Kind::Float:
        v = type.size == 4 ? load<float>(p, swap) : load<double>(p, swap);
        break;
      case Kind::Int:
        v = type.size == 1   ? load<std::int8_t>(p, swap)
            : type.size == 2 ? load<std::int16_t>(p, swap)
            : type.size == 4 ? load<std::int32_t>(p, swap)
                             : load<std::int64_t>(p, swap);
        break;
      case Kind::UInt:
        v = type.size == 1   ? load<std::uint8_t>(p, swap)
            : type.size == 2 ? load<std::uint16_t>(p, swap)
            : type.size == 4 ? load<std::uint32_t>(p, swap)
                             : load<std::uint64_t>(p, swap);
        break;
    }
    out[i] = v;
  }
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Whitespace-separated ascii numbers in [p, end): exactly `count` of them.
template <class Fail>
void asciiValues(const char* p, const char* end, std::size_t count, std::vector<double>& out,
                 Fail fail) {
  out.clear();
  out.reserve(count);
  for (;;) {
    while (p < end && isSpace(*p)) ++p;
    if (p == end) break;
    if (out.size() == count) fail("more than " + std::to_string(count) + " values");
    if (*p == '+') ++p;
    double v = 0.0;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) {
      const char* stop = p;
      while (stop < end && !isSpace(*stop)) ++stop;
      fail("expected a number, found '" +
           printable(std::string_view(p, static_cast<std::size_t>(stop - p))) + "'");
    }
    out.push_back(v);
    p = r.ptr;
    if (p < end && !isSpace(*p)) {
      const char* stop = p;
      while (stop < end && !isSpace(*stop)) ++stop;
      fail("expected a number, found '" +
           printable(std::string_view(r.ptr - 1, static_cast<std::size_t>(stop - r.ptr + 1))) +
           "'");
    }
  }
  if (out.size() != count)
    fail(std::to_string(out.size()) + " values, expected " + std::to_string(count));
}

// ---- the XML files ---------------------------------------------------------------------------

struct Tag {
  std::string name;
  std::map<std::string, std::string> attrs;
  bool closing = false, selfClosing = false;
  std::size_t begin = 0, end = 0;  // '<' and one past '>'
};

std::string unescape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '&') {
      static const std::pair<const char*, char> entities[] = {
          {"&amp;", '&'}, {"&lt;", '<'}, {"&gt;", '>'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool done = false;
      for (const auto& [e, c] : entities)
        if (s.compare(i, std::strlen(e), e) == 0) {
          out += c;
          i += std::strlen(e) - 1;
          done = true;
          break;
        }
      if (done) continue;
    }
    out += s[i];
  }
  return out;
}

// A tag scanner, enough for VTK's XML: elements, attributes, comments and declarations; no DTD.
class XmlScanner {
 public:
  XmlScanner(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  // The next tag from `pos`, or false at the end of the text.
  bool next(Tag& tag) {
    for (;;) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string::npos) return false;
      if (text_.compare(lt, 4, "<!--") == 0) {
        const std::size_t e = text_.find("-->", lt + 4);
        if (e == std::string::npos) fail(lt, "a comment without its end '-->'");
        pos_ = e + 3;
        continue;
      }
      if (text_.compare(lt, 2, "<?") == 0 || text_.compare(lt, 2, "<!") == 0) {
        const std::size_t e = text_.find('>', lt);
        if (e == std::string::npos) fail(lt, "a declaration without its '>'");
        pos_ = e + 1;
        continue;
      }
      parse(lt, tag);
      return true;
    }
  }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(std::size_t at, const std::string& what) const {
    throw InputError(file_, lineAt(text_, at), what);
  }

 private:
  void parse(std::size_t lt, Tag& tag) {
    tag = Tag{};
    tag.begin = lt;
    std::size_t i = lt + 1;
    if (i < text_.size() && text_[i] == '/') {
      tag.closing = true;
      ++i;
    }
    const std::size_t nameStart = i;
    while (i < text_.size() && !isSpace(text_[i]) && text_[i] != '>' && text_[i] != '/') ++i;
    tag.name = text_.substr(nameStart, i - nameStart);
    if (tag.name.empty()) fail(lt, "expected a tag name after '<'");
    for (;;) {
      while (i < text_.size() && isSpace(text_[i])) ++i;
      if (i >= text_.size()) fail(lt, "tag <" + printable(tag.name) + "> without its '>'");
      if (text_[i] == '>') {
        ++i;
        break;
      }
      if (text_[i] == '/' && i + 1 < text_.size() && text_[i + 1] == '>') {
        tag.selfClosing = true;
        i += 2;
        break;
      }
      const std::size_t a = i;
      while (i < text_.size() && text_[i] != '=' && !isSpace(text_[i]) && text_[i] != '>') ++i;
      const std::string key = text_.substr(a, i - a);
      while (i < text_.size() && isSpace(text_[i])) ++i;
      if (key.empty() || i >= text_.size() || text_[i] != '=')
        fail(a, "in <" + printable(tag.name) + ">: expected NAME=\"VALUE\", found '" +
                    printable(std::string_view(text_).substr(a, 20)) + "'");
      ++i;
      while (i < text_.size() && isSpace(text_[i])) ++i;
      if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\''))
        fail(a, "in <" + printable(tag.name) + ">: attribute " + printable(key) +
                    " without a quoted value");
      const char quote = text_[i];
      const std::size_t e = text_.find(quote, i + 1);
      if (e == std::string::npos)
        fail(a, "in <" + printable(tag.name) + ">: attribute " + printable(key) +
                    " without its closing quote");
      tag.attrs[key] = unescape(std::string_view(text_).substr(i + 1, e - i - 1));
      i = e + 1;
    }
    tag.end = i;
    pos_ = i;
  }

  const std::string& text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

std::string attr(const Tag& t, const std::string& key, const std::string& fallback = "") {
  const auto it = t.attrs.find(key);
  return it == t.attrs.end() ? fallback : it->second;
}

// A non-negative integer attribute, bounded so that a corrupt one cannot ask for the moon.
std::size_t countAttr(const XmlScanner& xml, const Tag& t, const std::string& key,
                      std::size_t fallback, bool required) {
  const auto it = t.attrs.find(key);
  if (it == t.attrs.end()) {
    if (required) xml.fail(t.begin, "<" + t.name + "> without its " + key + " attribute");
    return fallback;
  }
  unsigned long long v = 0;
  const std::string& s = it->second;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v > (1ull << 40))
    xml.fail(t.begin, "<" + t.name + "> " + key + "=\"" + printable(s) +
                          "\": expected a non-negative integer");
  return static_cast<std::size_t>(v);
}

// Bytes one after another from raw memory or from base64 text (padding may end a block in the
// middle: VTK encodes a compressed array's header and its blocks separately).
class ByteStream {
 public:
  ByteStream(const char* p, const char* end, bool base64) : p_(p), end_(end), base64_(base64) {}

  // n bytes, or nullptr when fewer are left.
  const unsigned char* take(std::size_t n) {
    if (!base64_) {
      if (static_cast<std::size_t>(end_ - p_) < n) return nullptr;
      const auto* r = reinterpret_cast<const unsigned char*>(p_);
      p_ += n;
      return r;
    }
    // A base64 text of k characters holds at most 3k/4 bytes: refuse early what cannot be there.
    if (n > static_cast<std::size_t>(end_ - p_) / 4 * 3 + 3 + pending_.size()) return nullptr;
    buffer_.clear();
    buffer_.reserve(n);
    while (buffer_.size() < n) {
      if (!pending_.empty()) {
        buffer_.push_back(pending_.front());
        pending_.erase(pending_.begin());
        continue;
      }
      int quad[4], k = 0, pad = 0;
      while (k < 4) {
        if (p_ >= end_) return nullptr;
        const char c = *p_++;
        if (isSpace(c)) continue;
        int v;
        if (c >= 'A' && c <= 'Z') v = c - 'A';
        else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
        else if (c >= '0' && c <= '9') v = c - '0' + 52;
        else if (c == '+') v = 62;
        else if (c == '/') v = 63;
        else if (c == '=' && k >= 2) v = 0, ++pad;
        else {
          bad_ = c;
          return nullptr;
        }
        if (pad && c != '=') {
          bad_ = c;
          return nullptr;
        }
        quad[k++] = v;
      }
      const unsigned bits = (static_cast<unsigned>(quad[0]) << 18) |
                            (static_cast<unsigned>(quad[1]) << 12) |
                            (static_cast<unsigned>(quad[2]) << 6) | static_cast<unsigned>(quad[3]);
      const unsigned char bytes[3] = {static_cast<unsigned char>(bits >> 16),
                                      static_cast<unsigned char>(bits >> 8),
                                      static_cast<unsigned char>(bits)};
      for (int j = 0; j < 3 - pad; ++j) {
        if (buffer_.size() < n) buffer_.push_back(bytes[j]);
        else pending_.push_back(bytes[j]);
      }
    }
    return buffer_.data();
  }
  char badCharacter() const { return bad_; }

 private:
  const char* p_;
  const char* end_;
  bool base64_;
  std::vector<unsigned char> buffer_, pending_;
  char bad_ = 0;
};

struct XmlContext {
  const std::string& text;
  const std::string& file;
  const XmlScanner& xml;
  bool big = false;
  int headerSize = 4;
  bool zlib = false;
  std::size_t appended = std::string::npos;  // first byte after AppendedData's '_'
  bool appendedBase64 = false;
};

struct ArrayRef {
  Tag tag;
  std::size_t contentBegin = 0, contentEnd = 0;  // inline data
};

std::uint64_t headerWord(const unsigned char* p, const XmlContext& c) {
  // Not through double: a corrupt UInt64 word near 2^64 has no exact double.
  const bool swap = c.big == hostLittle();
  return c.headerSize == 4 ? loadAs<std::uint32_t>(p, swap) : loadAs<std::uint64_t>(p, swap);
}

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
                [&](const std::string& w) { fail(w); });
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
  ByteStream in(c.text.data() + begin, c.text.data() + end, base64);
  auto need = [&](std::size_t n, const char* what) {
    const unsigned char* p = in.take(n);
    if (!p) {
      if (in.badCharacter())
        fail(std::string("'") + printable(std::string(1, in.badCharacter())) +
             "' in base64 data");
      fail(std::string("truncated: the data ends inside its ") + what);
    }
    return p;
  };
  const std::size_t hs = static_cast<std::size_t>(c.headerSize);
  const std::size_t bytes = count * static_cast<std::size_t>(type->size);
  auto sizeCheck = [&](std::uint64_t got) {
    if (got != bytes)
      fail(std::to_string(got) + " bytes of data, expected " + std::to_string(tuples) + " x " +
           std::to_string(out.components) + " " + typeName + " (" + std::to_string(bytes) +
           " bytes)");
  };
  if (!c.zlib) {
    sizeCheck(headerWord(need(hs, "header"), c));
    convert(need(bytes, "values"), count, *type, c.big, out.values);
    return out;
  }
  const std::uint64_t blocks = headerWord(need(hs, "compression header"), c);
  const std::uint64_t blockSize = headerWord(need(hs, "compression header"), c);
  const std::uint64_t lastSize = headerWord(need(hs, "compression header"), c);
  const std::uint64_t last = lastSize ? lastSize : blockSize;
  if (blocks == 0) {
    sizeCheck(0);
    return out;
  }
  if (blockSize == 0 || blocks > bytes / blockSize + 1 || last > blockSize)
    fail("compression header: " + std::to_string(blocks) + " blocks of " +
         std::to_string(blockSize) + " bytes, the last of " + std::to_string(lastSize) +
         ", for " + std::to_string(bytes) + " bytes of values");
  sizeCheck((blocks - 1) * blockSize + last);
  // zlib cannot shrink data more than about 1032 times: a header asking for more is corrupt.
  if (bytes / 1100 > end - begin)
    fail(std::to_string(bytes) + " bytes of values cannot come from " +
         std::to_string(end - begin) + " bytes of compressed data");
  std::vector<std::uint64_t> sizes(blocks);
  for (auto& s : sizes) s = headerWord(need(hs, "compression header"), c);
  std::vector<unsigned char> raw(bytes);
  std::size_t at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t want = b + 1 == blocks ? last : blockSize;
    if (sizes[b] > end - begin) fail("truncated: the data ends inside a compressed block");
    const unsigned char* src = need(static_cast<std::size_t>(sizes[b]), "compressed blocks");
    uLongf got = static_cast<uLongf>(want);
    const int rc = uncompress(raw.data() + at, &got, src, static_cast<uLong>(sizes[b]));
    if (rc != Z_OK || got != want)
      fail("zlib block " + std::to_string(b + 1) + " of " + std::to_string(blocks) +
           " does not decompress to " + std::to_string(want) + " bytes (" +
           (rc == Z_OK ? std::to_string(got) + " bytes" : std::string(zError(rc))) + ")");
    at += static_cast<std::size_t>(want);
  }
  convert(raw.data(), count, *type, c.big, out.values);
  return out;
}

}  // namespace

Frame readVtkXml(const std::string& text, const std::string& file) {
  XmlScanner xml(text, file);
  XmlContext c{text, file, xml};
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
        xml.fail(tag.begin, "byte_order '" + printable(order) +
                                "', expected LittleEndian or BigEndian");
      c.big = order == "BigEndian";
      const std::string header = attr(tag, "header_type", "UInt32");
      if (header != "UInt32" && header != "UInt64")
        xml.fail(tag.begin, "header_type '" + printable(header) + "', expected UInt32 or UInt64");
      c.headerSize = header == "UInt32" ? 4 : 8;
      const std::string compressor = attr(tag, "compressor");
      if (!compressor.empty() && compressor != "vtkZLibDataCompressor")
        xml.fail(tag.begin, "compressor '" + printable(compressor) +
                                "' is not read (only vtkZLibDataCompressor)");
      c.zlib = !compressor.empty();
      if (!tag.selfClosing) open.push_back(tag.name);
      continue;
    }
    if (tag.name == "AppendedData") {
      const std::string encoding = attr(tag, "encoding", "raw");
      if (encoding != "raw" && encoding != "base64")
        xml.fail(tag.begin, "AppendedData encoding '" + printable(encoding) +
                                "', expected raw or base64");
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
      if (parent == "PointData") f.where = 'P';
      else if (parent == "Points") f.where = 'X';
      else if (parent == "FieldData") f.where = 'F';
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
        xml.fail(f.ref.tag.begin, "DataArray '" + printable(key) + "': " +
                                      std::to_string(a.components) +
                                      " components here, " +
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

std::vector<PvdEntry> readPvd(const std::string& text, const std::string& file) {
  XmlScanner xml(text, file);
  Tag tag;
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

// ---- legacy .vtk ---------------------------------------------------------------------------

namespace {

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
    if (mode == "BINARY") binary_ = true;
    else if (mode != "ASCII") fail("expected ASCII or BINARY, found '" + printable(mode) + "'");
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
        if (w == "CELLS") cells = n;
        else cells += n;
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
          if (w == "TEXTURE_COORDINATES") type = word();
          else type = binary_ ? "unsigned_char" : "float";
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
          if (word() == "LOOKUP_TABLE") word();
          else pos_ = save2;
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
    unsigned long long v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (w.empty() || r.ec != std::errc() || r.ptr != w.data() + w.size() || v > (1ull << 40))
      fail(std::string("expected ") + what + ", found '" + printable(w) + "'");
    return static_cast<std::size_t>(v);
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
        if (p == end) fail(std::to_string(i) + " of " + std::to_string(count) + " values, then the end of the file");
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
