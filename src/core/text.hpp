// Numbers as text, the one place they are formatted: the shortest decimal that reads back to
// exactly the same double (std::to_chars) for messages and files, and printf's %.15g for the
// tables printed on the terminal.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

namespace wctgv {

// A piece of a file quoted in a message: up to `max` bytes, cut at the end of the line, bytes that
// are not printable ASCII as \xNN, so that the message stays one readable line.
inline std::string printable(std::string_view text, std::size_t max = 40) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < text.size() && i < max; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n' || c == '\r') break;
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

inline std::string shortestText(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

// printf("%.15g"): what the command-line output and the CSV that `wctgv solution` prints use.
inline std::string formatNumber(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.15g", value);
  return buffer;
}

// printf("%.4g"): a number in a human-facing line (progress, run times); files keep full
// precision.
inline std::string fourDigits(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

// printf("%.3e"): the columns of the tables printed on the terminal (4 significant digits).
inline std::string scientificText(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3e", value);
  return buffer;
}

}  // namespace wctgv
