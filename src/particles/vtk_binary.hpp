// The binary data of VTK's XML files (format="binary" inline, or in <AppendedData>): raw bytes or
// base64 text, behind a header that gives its byte count, or zlib's table of compressed blocks
// (vtkZLibDataCompressor). What the bytes are is the caller's: this only undoes the encoding and
// checks the header against the bytes the array's type and size need.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace wctgv::particles::vtk {

// From the <VTKFile> attributes byte_order, header_type and compressor.
struct BinaryLayout {
  bool big = false;
  int headerSize = 4;  // bytes of a header word: UInt32 or UInt64
  bool zlib = false;
};

class ByteStream;

class BinaryData {
 public:
  // [begin, end) holds the data and may run past it (appended data runs to the file's end).
  // `fail(message)` throws; messages name what in the data is wrong, the caller names the array.
  BinaryData(const char* begin, const char* end, bool base64, const BinaryLayout& layout,
             std::function<void(const std::string&)> fail);
  ~BinaryData();

  // The `bytes` bytes of one array, valid while this lives; `expected` names them for the
  // header's message ("TUPLES x COMPONENTS TYPE").
  const unsigned char* values(std::size_t bytes, const std::string& expected);

 private:
  const unsigned char* need(std::size_t n, const char* what);
  std::uint64_t headerWord(const char* what);

  std::size_t size_;  // of [begin, end)
  BinaryLayout layout_;
  std::function<void(const std::string&)> fail_;
  std::unique_ptr<ByteStream> in_;
  std::vector<unsigned char> raw_;  // decompressed
};

}  // namespace wctgv::particles::vtk
