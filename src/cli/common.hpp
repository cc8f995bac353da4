// Option parsing shared by the subcommands: values CLI11 cannot check by type alone.
#pragma once

#include <string>

#include "scene/scene.hpp"

namespace wctgv::cli {

// The whole text as a number; UsageError naming `flag` otherwise.
double parseNumber(const std::string& text, const std::string& flag);
// "inf" (inviscid) or a number > 0; UsageError naming --reynolds otherwise.
double parseReynolds(const std::string& text);

// Sets the Scene's choice `key` (a wctgvDict key: "solver", "initialState", ...) from a flag's
// word, through the Scene's field table; UsageError naming `flag` and the choices otherwise.
void setChoice(Scene& scene, const std::string& key, const std::string& word,
               const std::string& flag);

}  // namespace wctgv::cli
