#include "particles/vtk_binary.hpp"

#include <zlib.h>

#include <cstdint>

#include "core/text.hpp"
#include "particles/vtk_values.hpp"

namespace wctgv::particles::vtk {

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
        if (c >= 'A' && c <= 'Z')
          v = c - 'A';
        else if (c >= 'a' && c <= 'z')
          v = c - 'a' + 26;
        else if (c >= '0' && c <= '9')
          v = c - '0' + 52;
        else if (c == '+')
          v = 62;
        else if (c == '/')
          v = 63;
        else if (c == '=' && k >= 2)
          v = 0, ++pad;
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
        if (buffer_.size() < n)
          buffer_.push_back(bytes[j]);
        else
          pending_.push_back(bytes[j]);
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

BinaryData::BinaryData(const char* begin, const char* end, bool base64, const BinaryLayout& layout,
                       std::function<void(const std::string&)> fail)
    : size_(static_cast<std::size_t>(end - begin)),
      layout_(layout),
      fail_(std::move(fail)),
      in_(std::make_unique<ByteStream>(begin, end, base64)) {}

BinaryData::~BinaryData() = default;

const unsigned char* BinaryData::need(std::size_t n, const char* what) {
  const unsigned char* p = in_->take(n);
  if (!p) {
    if (in_->badCharacter())
      fail_(std::string("'") + printable(std::string(1, in_->badCharacter())) + "' in base64 data");
    fail_(std::string("truncated: the data ends inside its ") + what);
  }
  return p;
}

std::uint64_t BinaryData::headerWord(const char* what) {
  // Not through double: a corrupt UInt64 word near 2^64 has no exact double.
  const unsigned char* p = need(static_cast<std::size_t>(layout_.headerSize), what);
  const bool swap = layout_.big == hostLittle();
  return layout_.headerSize == 4 ? loadAs<std::uint32_t>(p, swap) : loadAs<std::uint64_t>(p, swap);
}

const unsigned char* BinaryData::values(std::size_t bytes, const std::string& expected) {
  auto sizeCheck = [&](std::uint64_t got) {
    if (got != bytes)
      fail_(std::to_string(got) + " bytes of data, expected " + expected + " (" +
            std::to_string(bytes) + " bytes)");
  };
  if (!layout_.zlib) {
    sizeCheck(headerWord("header"));
    return need(bytes, "values");
  }
  const std::uint64_t blocks = headerWord("compression header");
  const std::uint64_t blockSize = headerWord("compression header");
  const std::uint64_t lastSize = headerWord("compression header");
  const std::uint64_t last = lastSize ? lastSize : blockSize;
  raw_.clear();
  if (blocks == 0) {
    sizeCheck(0);
    return raw_.data();
  }
  if (blockSize == 0 || blocks > bytes / blockSize + 1 || last > blockSize)
    fail_("compression header: " + std::to_string(blocks) + " blocks of " +
          std::to_string(blockSize) + " bytes, the last of " + std::to_string(lastSize) + ", for " +
          std::to_string(bytes) + " bytes of values");
  sizeCheck((blocks - 1) * blockSize + last);
  // zlib cannot shrink data more than about 1032 times: a header asking for more is corrupt.
  if (bytes / 1100 > size_)
    fail_(std::to_string(bytes) + " bytes of values cannot come from " + std::to_string(size_) +
          " bytes of compressed data");
  std::vector<std::uint64_t> sizes(blocks);
  for (auto& s : sizes) s = headerWord("compression header");
  raw_.resize(bytes);
  std::size_t at = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t want = b + 1 == blocks ? last : blockSize;
    if (sizes[b] > size_) fail_("truncated: the data ends inside a compressed block");
    const unsigned char* src = need(static_cast<std::size_t>(sizes[b]), "compressed blocks");
    uLongf got = static_cast<uLongf>(want);
    const int rc = uncompress(raw_.data() + at, &got, src, static_cast<uLong>(sizes[b]));
    if (rc != Z_OK || got != want)
      fail_("zlib block " + std::to_string(b + 1) + " of " + std::to_string(blocks) +
            " does not decompress to " + std::to_string(want) + " bytes (" +
            (rc == Z_OK ? std::to_string(got) + " bytes" : std::string(zError(rc))) + ")");
    at += static_cast<std::size_t>(want);
  }
  return raw_.data();
}

}  // namespace wctgv::particles::vtk
