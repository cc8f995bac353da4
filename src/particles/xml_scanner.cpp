#include "particles/xml_scanner.hpp"

#include <cstring>
#include <string_view>
#include <utility>

#include "core/error.hpp"
#include "core/text.hpp"
#include "particles/vtk_values.hpp"

namespace wctgv::particles::vtk {
namespace {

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

}  // namespace

bool XmlScanner::next(Tag& tag) {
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

void XmlScanner::fail(std::size_t at, const std::string& what) const {
  throw InputError(file_, lineAt(text_, at), what);
}

void XmlScanner::parse(std::size_t lt, Tag& tag) {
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

std::string attr(const Tag& t, const std::string& key, const std::string& fallback) {
  const auto it = t.attrs.find(key);
  return it == t.attrs.end() ? fallback : it->second;
}

std::size_t countAttr(const XmlScanner& xml, const Tag& t, const std::string& key,
                      std::size_t fallback, bool required) {
  const auto it = t.attrs.find(key);
  if (it == t.attrs.end()) {
    if (required) xml.fail(t.begin, "<" + t.name + "> without its " + key + " attribute");
    return fallback;
  }
  const std::string& s = it->second;
  const auto v = countOf(s);
  if (!v)
    xml.fail(t.begin, "<" + t.name + "> " + key + "=\"" + printable(s) +
                          "\": expected a non-negative integer");
  return *v;
}

}  // namespace wctgv::particles::vtk
