// Option parsing shared by the subcommands: values CLI11 cannot check by type alone.
#pragma once

#include <map>
#include <string>

#include "run/runner.hpp"
#include "scene/scene.hpp"

namespace CLI {
class App;
}

namespace wctgv::cli {

// The whole text as a number; UsageError naming `flag` otherwise.
double parseNumber(const std::string& text, const std::string& flag);
// "inf" (inviscid) or a number > 0; UsageError naming --reynolds otherwise.
double parseReynolds(const std::string& text);

// Sets the Scene's choice `key` (a wctgvDict key: "solver", "initialState", ...) from a flag's
// word, through the Scene's field table; UsageError naming `flag` and the choices otherwise.
void setChoice(Scene& scene, const std::string& key, const std::string& word,
               const std::string& flag);

// The runner's own settings (run::Setting) as flags of `sub`, each given one stored in `into` by
// name; a name `sub` already has is skipped (run-case offers every runner's).
void addSettings(CLI::App& sub, const run::Runner& runner,
                 std::map<std::string, std::string>& into);

}  // namespace wctgv::cli
