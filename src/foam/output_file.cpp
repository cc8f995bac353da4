#include "foam/output_file.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>

#include "core/error.hpp"

namespace wctgv::foam {

OutputFile::OutputFile(const std::string& path) : path_(path), buffer_(1 << 20) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw IoError(path + ": cannot create: " + std::strerror(errno));
}

OutputFile::~OutputFile() {
  if (file_) std::fclose(file_);
}

void OutputFile::drain() {
  if (used_ && std::fwrite(buffer_.data(), 1, used_, file_) != used_)
    throw IoError(path_ + ": write failed: " + std::strerror(errno));
  used_ = 0;
}

void OutputFile::text(std::string_view s) {
  if (s.size() > buffer_.size()) {
    drain();
    raw(s.data(), s.size());
    return;
  }
  reserve(s.size());
  std::memcpy(buffer_.data() + used_, s.data(), s.size());
  used_ += s.size();
}

void OutputFile::number(double v) {
  reserve(32);
  used_ = static_cast<std::size_t>(
      std::to_chars(buffer_.data() + used_, buffer_.data() + used_ + 32, v).ptr - buffer_.data());
}

void OutputFile::label(std::int64_t v) {
  reserve(24);
  used_ = static_cast<std::size_t>(
      std::to_chars(buffer_.data() + used_, buffer_.data() + used_ + 24, v).ptr - buffer_.data());
}

void OutputFile::raw(const void* data, std::size_t bytes) {
  drain();
  if (bytes && std::fwrite(data, 1, bytes, file_) != bytes)
    throw IoError(path_ + ": write failed: " + std::strerror(errno));
}

void OutputFile::close() {
  drain();
  const bool ok = std::fflush(file_) == 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) throw IoError(path_ + ": write failed: " + std::strerror(errno));
}

}  // namespace wctgv::foam
