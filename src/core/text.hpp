// Numbers as text: the shortest decimal that reads back to exactly the same double
// (std::to_chars), for messages and files alike.
#pragma once

#include <charconv>
#include <string>

namespace wctgv {

inline std::string shortestText(double value) {
  char buffer[32];
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, value).ptr);
}

}  // namespace wctgv
