#include "particles/vtk_values.hpp"

#include <cctype>
#include <cstdint>
#include <map>

namespace wctgv::particles::vtk {
namespace {

template <class T>
double load(const unsigned char* p, bool swap) {
  return static_cast<double>(loadAs<T>(p, swap));
}

}  // namespace

std::optional<Type> xmlType(const std::string& name) {
  static const std::map<std::string, Type> types{
      {"Int8", {Kind::Int, 1}},     {"UInt8", {Kind::UInt, 1}},  {"Int16", {Kind::Int, 2}},
      {"UInt16", {Kind::UInt, 2}},  {"Int32", {Kind::Int, 4}},   {"UInt32", {Kind::UInt, 4}},
      {"Int64", {Kind::Int, 8}},    {"UInt64", {Kind::UInt, 8}}, {"Float32", {Kind::Float, 4}},
      {"Float64", {Kind::Float, 8}}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

std::optional<Type> legacyType(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  static const std::map<std::string, Type> types{
      {"char", {Kind::Int, 1}},         {"unsigned_char", {Kind::UInt, 1}},
      {"short", {Kind::Int, 2}},        {"unsigned_short", {Kind::UInt, 2}},
      {"int", {Kind::Int, 4}},          {"unsigned_int", {Kind::UInt, 4}},
      {"long", {Kind::Int, 8}},         {"unsigned_long", {Kind::UInt, 8}},
      {"vtktypeint64", {Kind::Int, 8}}, {"vtktypeuint64", {Kind::UInt, 8}},
      {"vtkidtype", {Kind::Int, 8}},    {"float", {Kind::Float, 4}},
      {"double", {Kind::Float, 8}}};
  const auto it = types.find(name);
  if (it == types.end()) return std::nullopt;
  return it->second;
}

void convert(const unsigned char* bytes, std::size_t count, Type type, bool big,
             std::vector<double>& out) {
  const bool swap = big == hostLittle();
  out.resize(count);
  if (count == 0) return;  // `bytes` may be null then (an empty compressed array)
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

long lineAt(const std::string& text, std::size_t pos) {
  pos = std::min(pos, text.size());
  return 1 +
         static_cast<long>(std::count(text.begin(), text.begin() + static_cast<long>(pos), '\n'));
}

std::optional<std::size_t> countOf(std::string_view text) {
  unsigned long long v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || v > (1ull << 40))
    return std::nullopt;
  return static_cast<std::size_t>(v);
}

}  // namespace wctgv::particles::vtk
