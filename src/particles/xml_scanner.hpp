// A tag scanner, enough for VTK's XML (.vtp, .vtu, .pvd): elements, attributes, comments and
// declarations; no DTD, and the text between tags left to the reader, which alone knows whether
// it is numbers, base64 or raw bytes.
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace wctgv::particles::vtk {

struct Tag {
  std::string name;
  std::map<std::string, std::string> attrs;  // entities (&amp; ...) replaced
  bool closing = false, selfClosing = false;
  std::size_t begin = 0, end = 0;  // '<' and one past '>'
};

class XmlScanner {
 public:
  // Both are kept by reference: they must outlive the scanner.
  XmlScanner(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  // The next tag after the last one, or false at the end of the text.
  bool next(Tag& tag);
  // An InputError naming the file and the line of `at`.
  [[noreturn]] void fail(std::size_t at, const std::string& what) const;

 private:
  void parse(std::size_t lt, Tag& tag);

  const std::string& text_;
  const std::string& file_;
  std::size_t pos_ = 0;
};

std::string attr(const Tag& t, const std::string& key, const std::string& fallback = "");

// A count attribute (particles, components, tuples, an offset): `fallback` when absent unless
// `required`; the scanner's InputError otherwise.
std::size_t countAttr(const XmlScanner& xml, const Tag& t, const std::string& key,
                      std::size_t fallback, bool required);

}  // namespace wctgv::particles::vtk
