// A buffered output file for large OpenFOAM lists: numbers are formatted straight into a buffer
// (std::to_chars), never through iostreams, and flushed in 1 MiB blocks.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace wctgv::foam {

class OutputFile {
 public:
  explicit OutputFile(const std::string& path);  // IoError when it cannot be created
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  void text(std::string_view s);
  void put(char c) {
    if (used_ + 1 > buffer_.size()) drain();
    buffer_[used_++] = c;
  }
  void number(double v);
  void label(std::int64_t v);
  void raw(const void* data, std::size_t bytes);
  void close();  // IoError on a failed write (disk full): the caller's staging dir is discarded

 private:
  void reserve(std::size_t n) {
    if (used_ + n > buffer_.size()) drain();
  }
  void drain();
  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace wctgv::foam
