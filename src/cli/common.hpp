// Option parsing shared by the subcommands: values CLI11 cannot check by type alone.
#pragma once

#include <string>

namespace wctgv::cli {

// The whole text as a number; UsageError naming `flag` otherwise.
double parseNumber(const std::string& text, const std::string& flag);
// "inf" (inviscid) or a number > 0; UsageError naming --reynolds otherwise.
double parseReynolds(const std::string& text);

}  // namespace wctgv::cli
