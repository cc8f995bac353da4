#include "cli/common.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "core/error.hpp"

namespace wctgv::cli {

double parseNumber(const std::string& text, const std::string& flag) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
    throw UsageError(flag + ": expected a number, got '" + text + "'");
  return value;
}

double parseReynolds(const std::string& text) {
  if (text == "inf" || text == "infinity") return std::numeric_limits<double>::infinity();
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || value <= 0.0)
    throw UsageError("--reynolds: expected a number > 0 or 'inf', got '" + text + "'");
  return value;
}
void setChoice(Scene& scene, const std::string& key, const std::string& word,
               const std::string& flag) {
  const Field<Scene>* f = findField(sceneFields(), key);
  if (!f || f->kind != FieldKind::Choice) throw std::logic_error("setChoice: no choice " + key);
  f->setWord(scene, word, flag);
}

}  // namespace wctgv::cli
