#include "cli/common.hpp"

#include <CLI/CLI.hpp>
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

void addSettings(CLI::App& sub, const run::Runner& runner,
                 std::map<std::string, std::string>& into) {
  for (const run::Setting& s : runner.settings()) {
    const std::string name = s.name, flag = "--" + s.name;
    if (sub.get_option_no_throw(flag)) continue;
    if (s.kind == run::Setting::Kind::Switch) {
      sub.add_flag_callback(
          flag, [&into, name] { into[name] = "true"; }, s.help);
      continue;
    }
    CLI::Option* opt = sub.add_option_function<std::string>(
        flag, [&into, name](const std::string& v) { into[name] = v; }, s.help);
    opt->default_str(s.value);
    if (s.kind == run::Setting::Kind::Choice) opt->check(CLI::IsMember(s.choices));
  }
}

}  // namespace wctgv::cli
