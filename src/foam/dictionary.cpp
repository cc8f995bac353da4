#include "foam/dictionary.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/text.hpp"

namespace wctgv::foam {
namespace {

bool isPunct(char c) {
  return c == '{' || c == '}' || c == '(' || c == ')' || c == '[' || c == ']' || c == ';' ||
         c == ',';
}

bool parseDouble(std::string_view s, double& value) {
  if (s.empty()) return false;
  const char* first = s.data();
  if (*first == '+') ++first;
  const auto result = std::from_chars(first, s.data() + s.size(), value);
  if (result.ec == std::errc() && result.ptr == s.data() + s.size()) return true;
  // from_chars does not take "inf"/"nan" in every spelling OpenFOAM writes; those stay words.
  return false;
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case Token::Kind::String:
      return "\"" + printable(t.text) + "\"";
    default:
      return "'" + printable(t.text) + "'";
  }
}

std::string joined(const std::vector<Token>& tokens) {
  std::string s;
  for (const auto& t : tokens) s += (s.empty() ? "" : " ") + t.text;
  return printable(s, 80);
}

}  // namespace

Tokenizer::Tokenizer(std::string_view text, std::string file)
    : text_(text), file_(std::move(file)) {}

void Tokenizer::skipSpaceAndComments() {
  while (pos_ < text_.size()) {
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++pos_;
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
      const long start = line_;
      pos_ += 2;
      while (pos_ + 1 < text_.size() && !(text_[pos_] == '*' && text_[pos_ + 1] == '/')) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (pos_ + 1 >= text_.size()) throw InputError(file_, start, "unterminated /* comment");
      pos_ += 2;
    } else {
      return;
    }
  }
}

bool Tokenizer::next(Token& token) {
  skipSpaceAndComments();
  if (pos_ >= text_.size()) return false;
  token.line = line_;
  const char c = text_[pos_];
  if (isPunct(c)) {
    token.kind = Token::Kind::Punct;
    token.text.assign(1, c);
    ++pos_;
    return true;
  }
  if (c == '"') {
    std::size_t end = pos_ + 1;
    std::string s;
    while (end < text_.size() && text_[end] != '"') {
      if (text_[end] == '\\' && end + 1 < text_.size()) ++end;
      if (text_[end] == '\n') throw InputError(file_, line_, "unterminated string");
      s += text_[end++];
    }
    if (end >= text_.size()) throw InputError(file_, line_, "unterminated string");
    token.kind = Token::Kind::String;
    token.text = std::move(s);
    pos_ = end + 1;
    return true;
  }
  std::size_t end = pos_;
  while (end < text_.size()) {
    const char d = text_[end];
    if (std::isspace(static_cast<unsigned char>(d)) || isPunct(d) || d == '"') break;
    if (d == '/' && end + 1 < text_.size() && (text_[end + 1] == '/' || text_[end + 1] == '*'))
      break;
    ++end;
  }
  token.text.assign(text_.substr(pos_, end - pos_));
  token.kind = parseDouble(token.text, token.number) ? Token::Kind::Number : Token::Kind::Word;
  pos_ = end;
  return true;
}

Dictionary Dictionary::parseEntries(Tokenizer& tokens, bool top, long line, int nesting) {
  if (nesting > kMaxDepth)
    throw InputError(tokens.file(), line,
                     "dictionaries nested more than " + std::to_string(kMaxDepth) + " deep");
  Dictionary d;
  d.file_ = tokens.file();
  d.line_ = line;
  Token t;
  while (tokens.next(t)) {
    if (t.kind == Token::Kind::Punct && t.text == "}") {
      if (top) throw InputError(d.file_, t.line, "unmatched '}'");
      return d;
    }
    if (t.kind == Token::Kind::Punct && t.text == ";") continue;  // stray ';' is harmless
    if (t.kind == Token::Kind::Punct)
      throw InputError(d.file_, t.line, "expected an entry name, got " + describe(t));
    Entry e;
    e.key = t.text;
    e.line = t.line;
    Token v;
    if (!tokens.next(v))
      throw InputError(d.file_, e.line, "entry '" + e.key + "': expected a value, got end of file");
    if (v.kind == Token::Kind::Punct && v.text == "{") {
      e.dict = std::make_shared<Dictionary>(parseEntries(tokens, false, v.line, nesting + 1));
    } else {
      int depth = 0;
      for (;;) {
        if (v.kind == Token::Kind::Punct) {
          if (v.text == "(" || v.text == "[" || v.text == "{") ++depth;
          if (v.text == ")" || v.text == "]" || v.text == "}") --depth;
          if (v.text == ";" && depth == 0) break;
          if (depth < 0)
            throw InputError(d.file_, v.line,
                             "entry '" + e.key + "': unbalanced " + describe(v) + ", expected ';'");
        }
        e.value.push_back(v);
        if (!tokens.next(v))
          throw InputError(d.file_, e.line,
                           "entry '" + e.key + "': expected ';' before end of file");
      }
    }
    d.entries_.push_back(std::move(e));
  }
  if (!top) throw InputError(d.file_, line, "'{' opened here is never closed");
  return d;
}

Dictionary Dictionary::parse(std::string_view text, const std::string& file) {
  Tokenizer tokens(text, file);
  return parseEntries(tokens, true, 1);
}

Dictionary Dictionary::read(const std::string& path) {
  return parse(readFile(path), path);
}

const Dictionary::Entry* Dictionary::find(const std::string& key) const {
  // The last definition wins, as in OpenFOAM.
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    if (it->key == key) return &*it;
  return nullptr;
}

const Dictionary::Entry& Dictionary::require(const std::string& key) const {
  const Entry* e = find(key);
  if (!e) throw InputError(file_, line_, "missing entry '" + key + "'");
  return *e;
}

std::string where(const Dictionary& dict, const Dictionary::Entry& entry) {
  return dict.file() + ":" + std::to_string(entry.line) + ": entry '" + printable(entry.key) +
         "': ";
}

double Dictionary::scalar(const std::string& key) const {
  const Entry& e = require(key);
  if (e.dict || e.value.size() != 1 || e.value[0].kind != Token::Kind::Number)
    throw InputError(where(*this, e) + "expected a number, got '" +
                     (e.dict ? std::string("{...}") : joined(e.value)) + "'");
  return e.value[0].number;
}

long Dictionary::integer(const std::string& key) const {
  const double v = scalar(key);
  const Entry& e = require(key);
  if (v != std::floor(v) || std::abs(v) > 9e15)
    throw InputError(where(*this, e) + "expected a whole number, got '" + e.value[0].text + "'");
  return static_cast<long>(v);
}

std::string Dictionary::word(const std::string& key) const {
  const Entry& e = require(key);
  if (e.dict || e.value.size() != 1 || e.value[0].kind == Token::Kind::Punct)
    throw InputError(where(*this, e) + "expected a single word, got '" +
                     (e.dict ? std::string("{...}") : joined(e.value)) + "'");
  return e.value[0].text;
}

const Dictionary& Dictionary::subDict(const std::string& key) const {
  const Entry& e = require(key);
  if (!e.dict) throw InputError(where(*this, e) + "expected a sub-dictionary { ... }");
  return *e.dict;
}

void Dictionary::set(Entry entry) {
  // The last definition is the one find() sees, so it is the one to replace.
  auto it = std::find_if(entries_.rbegin(), entries_.rend(),
                         [&](const Entry& e) { return e.key == entry.key; });
  if (it != entries_.rend())
    *it = std::move(entry);
  else
    entries_.push_back(std::move(entry));
}

void Dictionary::keepOnly(const std::vector<std::string>& keep) {
  entries_.erase(std::remove_if(entries_.begin(), entries_.end(),
                                [&](const Entry& e) {
                                  return std::find(keep.begin(), keep.end(), e.key) == keep.end();
                                }),
                 entries_.end());
}

Dictionary& Dictionary::subDictToChange(const std::string& key) {
  subDict(key);  // its checks and messages
  auto it = std::find_if(entries_.rbegin(), entries_.rend(),
                         [&](const Entry& e) { return e.key == key; });
  it->dict = std::make_shared<Dictionary>(*it->dict);
  return *it->dict;
}

void Dictionary::rejectUnknown(const std::vector<std::string>& allowed) const {
  for (const auto& e : entries_) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == e.key;
    if (known) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(where(*this, e) + "unknown entry; expected one of: " + list);
  }
}

}  // namespace wctgv::foam
