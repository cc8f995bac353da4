// JSON, read and written with nlohmann/json. Objects keep their keys in the order they were set
// (ordered_json), so a file reads in the order it was written. Numbers go through number(): JSON
// has no NaN or infinity, so those are null, and a whole number is written as one (100, not
// 100.0), as the shortest text of core/text.hpp writes it.
#pragma once

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace wctgv::json {

using Json = nlohmann::ordered_json;

inline Json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  if (v == std::floor(v) && std::abs(v) < 9007199254740992.0 && !(v == 0 && std::signbit(v)))
    return static_cast<std::int64_t>(v);
  return v;
}

// Two-space indented, with a final newline: how every JSON file of the toolkit is laid out.
inline std::string dump(const Json& j) {
  return j.dump(2) + "\n";
}

}  // namespace wctgv::json
