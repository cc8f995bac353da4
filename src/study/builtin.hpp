// The built-in studies as spec texts: `wctgv study NAME DIR` runs one, and
// `wctgv study --print NAME` prints it to copy and edit.
#pragma once

#include <string>
#include <vector>

namespace wctgv::study {

const std::vector<std::string>& builtinNames();
// The spec text, or nullptr for an unknown name.
const char* builtinSpec(const std::string& name);

}  // namespace wctgv::study
