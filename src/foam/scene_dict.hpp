// The Scene on disk: CASE/system/wctgvDict, an OpenFOAM dictionary that OpenFOAM ignores and every
// step of wctgv reads back. Unknown keys are rejected so that a typo fails loudly.
#pragma once

#include <string>

#include "foam/dictionary.hpp"
#include "scene/scene.hpp"

namespace wctgv::foam {

std::string sceneDictText(const Scene& scene);
// InputError naming the file, line and entry on a missing, unknown or malformed entry, and
// on a value out of range.
Scene sceneFromDict(const Dictionary& dict);
Scene readScene(const std::string& casePath);  // CASE/system/wctgvDict
std::string sceneDictPath(const std::string& casePath);
// Replaces CASE/system/wctgvDict with the scene's (written beside it and renamed into place).
void writeScene(const std::string& casePath, const Scene& scene);

}  // namespace wctgv::foam
