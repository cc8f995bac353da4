// OpenFOAM dictionaries (the FoamFile syntax): a tokenizer and a parsed tree for the small files
// (system/*, constant/*, system/wctgvDict, the headers of fields). Large lists inside fields are
// read by the field reader straight from the text, not through tokens.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace wctgv::foam {

struct Token {
  enum class Kind { Word, Number, String, Punct };
  Kind kind = Kind::Word;
  std::string text;  // the word, the string without quotes, the number as written, or the punct
  double number = 0.0;
  long line = 0;
};

// Splits FoamFile text into tokens, skipping // and /* */ comments. Numbers are tokens whose
// whole text parses as a double; words may contain letters, digits and _.:<>+-*/ as OpenFOAM's.
class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string file);
  bool next(Token& token);  // false at end of text
  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset, long line) {
    pos_ = offset;
    line_ = line;
  }
  long line() const { return line_; }
  const std::string& file() const { return file_; }
  std::string_view text() const { return text_; }

 private:
  void skipSpaceAndComments();
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  long line_ = 1;
};

class Dictionary {
 public:
  struct Entry {
    std::string key;
    long line = 0;
    std::vector<Token> value;          // the tokens before ';' (empty for a sub-dictionary)
    std::shared_ptr<Dictionary> dict;  // set for "key { ... }"
  };

  // InputError "FILE:LINE: ..." on a syntax error.
  static Dictionary parse(std::string_view text, const std::string& file);
  // Reads the file (IoError when absent) and parses it.
  static Dictionary read(const std::string& path);
  // Parses entries until the closing '}' (or the end when `top`), leaving the tokenizer after it.
  // `nesting` counts the enclosing dictionaries: InputError beyond kMaxDepth, where the recursion
  // would otherwise exhaust the stack on a file of nothing but "a{a{a{...".
  static Dictionary parseEntries(Tokenizer& tokens, bool top, long line, int nesting = 0);
  static constexpr int kMaxDepth = 64;

  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::vector<Entry>& entries() const { return entries_; }

  const Entry* find(const std::string& key) const;
  // InputError "FILE:LINE: missing entry 'key'" (the line of the dictionary).
  const Entry& require(const std::string& key) const;
  double scalar(const std::string& key) const;     // one number
  long integer(const std::string& key) const;      // one whole number
  std::string word(const std::string& key) const;  // one word or string
  const Dictionary& subDict(const std::string& key) const;
  // InputError on the first key that is not in `allowed`, listing what is.
  void rejectUnknown(const std::vector<std::string>& allowed) const;

  // Replaces the entry of the same key, or appends it: settings laid over defaults (a study's
  // over a Scene's). The entry keeps its own line, so messages point at where it was written.
  void set(Entry entry);
  // Removes every entry but those of `keep` (a study's defaults reduced to a block's preset key).
  void keepOnly(const std::vector<std::string>& keep);
  // The sub-dictionary `key` to change in place: copied first, since copies of a Dictionary
  // share their sub-dictionaries. InputError as subDict when absent.
  Dictionary& subDictToChange(const std::string& key);

 private:
  std::string file_;
  long line_ = 1;
  std::vector<Entry> entries_;
};

// "FILE:LINE: entry 'key': " for messages about one entry.
std::string where(const Dictionary& dict, const Dictionary::Entry& entry);

}  // namespace wctgv::foam
