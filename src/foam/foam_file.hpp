// One OpenFOAM file opened for reading: the FoamFile header parsed (format, arch, class), the
// body positioned after it, and fast readers for the lists that make up fields and meshes. A
// missing `name` is read from `name.gz` (gzip-compressed ascii, OpenFOAM's writeCompression).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "foam/dictionary.hpp"

namespace wctgv::foam {

struct Arch {
  int labelBytes = 4;
  int scalarBytes = 8;
};

// Components of an OpenFOAM primitive type name (scalar 1, vector 3, symmTensor 6, tensor 9,
// sphericalTensor 1, label 1); 0 for a name that is not one.
int componentsOf(const std::string& type);

class FoamFile {
 public:
  // IoError when neither `path` nor `path.gz` can be read; InputError for a bad header.
  static FoamFile open(const std::string& path);
  static FoamFile fromText(std::string text, const std::string& path);

  const std::string& path() const { return path_; }
  const Dictionary& header() const { return header_; }
  bool binary() const { return binary_; }
  const Arch& arch() const { return arch_; }
  const std::string& foamClass() const { return class_; }
  Tokenizer& tokens() { return tokens_; }

  // A list at the current position: "N ( ... )" or "N{value}", ascii or binary. `components`
  // values per element (vectors in ascii are "(x y z)"). `what` names it in messages.
  // An N{value} list larger than maxUniform elements is rejected.
  std::vector<double> readScalars(int components, const std::string& what,
                                  std::size_t maxUniform = std::size_t(1) << 27);
  // Non-negative labels (mesh addressing); InputError for one outside [0, 2^31).
  std::vector<std::int32_t> readLabels(const std::string& what);
  // A faceList "N ( k(a b ...) ... )" (ascii) into offsets and flat labels.
  void readFaces(std::vector<std::int32_t>& offsets, std::vector<std::int32_t>& labels,
                 const std::string& what);
  // Skips the value of an entry up to its ';', jumping over binary lists ("List<T> N (bytes)").
  void skipValue(const std::string& key, long keyLine);

  InputError error(const std::string& message) const;  // "FILE:LINE: message" at the position

 private:
  FoamFile(std::shared_ptr<const void> storage, std::string_view text, std::string path);
  long listSize(const std::string& what);
  void requireBytes(std::size_t elements, std::size_t bytesEach, const std::string& what);
  void expect(char c, const std::string& what);
  void skipSpace();
  double number(const std::string& what, std::size_t index);
  template <class T, class Binary, class Ascii>
  std::vector<T> readList(int components, const std::string& what, bool uniform,
                          std::size_t maxUniform, const char* noun, std::size_t binaryBytes,
                          Binary binaryValue, Ascii asciiValue);

  std::shared_ptr<const void> storage_;  // owns the bytes t_ views: a mapping or a string
  std::string_view t_;
  std::string path_;
  Tokenizer tokens_;
  Dictionary header_;
  bool binary_ = false;
  Arch arch_;
  std::string class_;
};

}  // namespace wctgv::foam
