// The few JSON pieces the toolkit writes (summary.json files): strings and numbers, the latter
// null when not finite, as JSON has no NaN.
#pragma once

#include <cmath>
#include <string>

#include "core/text.hpp"

namespace wctgv::json {

inline std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\u00";
      out += hex[(c >> 4) & 0xf];
      out += hex[c & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

inline std::string number(double v) {
  return std::isfinite(v) ? shortestText(v) : "null";
}

}  // namespace wctgv::json
